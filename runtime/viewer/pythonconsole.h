#pragma once

#include <QStringList>
#include <QWidget>

class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace somod::viewer {

// The Python console (docs/soview.md; thesis figure 6.3, ACE's shell): an output pane and an
// input line with its history (Up and Down). It only shows and collects lines: the window runs
// them (PythonSession).
class PythonConsole final : public QWidget {
    Q_OBJECT
public:
    explicit PythonConsole(QWidget* parent = nullptr);

    // What Python wrote; errors in red.
    void write(const QString& text, bool error = false);
    // The prompt: ">>>", or "..." inside a block.
    void setContinuation(bool more);
    // While a line or a script runs the input waits (Stop asks it to end); `why` says why it
    // cannot take lines (empty: it can).
    void setRunning(bool running);
    void setUnavailable(const QString& why);
    QString output() const;
    QLineEdit* input() const { return input_; }
    const QStringList& history() const { return history_; }

signals:
    void lineEntered(const QString& line);
    void stopRequested();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void enter();
    void updateInput();

    QPlainTextEdit* output_ = nullptr;
    QLabel* prompt_ = nullptr;
    QLineEdit* input_ = nullptr;
    QPushButton* stop_ = nullptr;
    QStringList history_;
    int recalled_ = 0;  // history_.size() when none is recalled
    QString draft_;     // what was typed before going up the history
    bool running_ = false;
    QString unavailable_;
};

}  // namespace somod::viewer
