#include "pythonconsole.h"

#include <QFontDatabase>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollBar>
#include <QTextCharFormat>
#include <QVBoxLayout>

namespace somod::viewer {

PythonConsole::PythonConsole(QWidget* parent) : QWidget(parent)
{
    const QFont fixed = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    output_ = new QPlainTextEdit(this);
    output_->setObjectName("pythonOutput");
    output_->setReadOnly(true);
    output_->setFont(fixed);
    output_->setMaximumBlockCount(5000);
    prompt_ = new QLabel(">>>", this);
    prompt_->setFont(fixed);
    input_ = new QLineEdit(this);
    input_->setObjectName("pythonInput");
    input_->setFont(fixed);
    input_->installEventFilter(this);
    stop_ = new QPushButton("Stop", this);
    stop_->setObjectName("pythonStop");
    stop_->setToolTip("Raises KeyboardInterrupt in the script or line running");
    auto* line = new QHBoxLayout;
    line->addWidget(prompt_);
    line->addWidget(input_, 1);
    line->addWidget(stop_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(output_, 1);
    layout->addLayout(line);
    connect(input_, &QLineEdit::returnPressed, this, &PythonConsole::enter);
    connect(stop_, &QPushButton::clicked, this, &PythonConsole::stopRequested);
    updateInput();
}

void PythonConsole::write(const QString& text, bool error)
{
    QTextCharFormat format;
    format.setForeground(error ? QColor(176, 0, 0) : palette().color(QPalette::Text));
    QTextCursor cursor(output_->document());
    cursor.movePosition(QTextCursor::End);
    cursor.insertText(text, format);
    output_->verticalScrollBar()->setValue(output_->verticalScrollBar()->maximum());
}

QString PythonConsole::output() const
{
    return output_->toPlainText();
}

void PythonConsole::setContinuation(bool more)
{
    prompt_->setText(more ? "..." : ">>>");
}

void PythonConsole::setRunning(bool running)
{
    running_ = running;
    updateInput();
}

void PythonConsole::setUnavailable(const QString& why)
{
    unavailable_ = why;
    updateInput();
}

void PythonConsole::updateInput()
{
    input_->setEnabled(!running_ && unavailable_.isEmpty());
    input_->setPlaceholderText(!unavailable_.isEmpty() ? unavailable_
                               : running_              ? "running: Stop raises KeyboardInterrupt in it"
                                                       : "a Python line: vh = vhnew(\"bob\")");
    stop_->setEnabled(running_);
    if (input_->isEnabled() && isVisible())
        input_->setFocus();
}

void PythonConsole::enter()
{
    const QString line = input_->text();
    if (!line.trimmed().isEmpty() && (history_.isEmpty() || history_.back() != line))
        history_ << line;
    recalled_ = int(history_.size());
    draft_.clear();
    input_->clear();
    write(prompt_->text() + ' ' + line + '\n');
    emit lineEntered(line);
}

bool PythonConsole::eventFilter(QObject* watched, QEvent* event)
{
    if (watched != input_ || event->type() != QEvent::KeyPress)
        return QWidget::eventFilter(watched, event);
    const int key = static_cast<QKeyEvent*>(event)->key();
    if (key != Qt::Key_Up && key != Qt::Key_Down)
        return QWidget::eventFilter(watched, event);
    if (recalled_ == int(history_.size()))
        draft_ = input_->text();
    recalled_ = std::clamp(recalled_ + (key == Qt::Key_Up ? -1 : 1), 0, int(history_.size()));
    input_->setText(recalled_ < int(history_.size()) ? history_[recalled_] : draft_);
    return true;
}

}  // namespace somod::viewer
