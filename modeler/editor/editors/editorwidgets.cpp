#include "editorwidgets.h"

#include <QAbstractButton>
#include <QCompleter>
#include <QCoreApplication>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>

#include "somod/common/references.h"

namespace somod::editor {
namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("somod::editor::EditorWidgets", text);
}

}  // namespace

NumberSpinBox::NumberSpinBox(QWidget* parent) : NumberSpinBox(-1e9, 1e9, 6, 1, parent) {}

NumberSpinBox::NumberSpinBox(double minimum, double maximum, int decimals, double step, QWidget* parent)
    : QDoubleSpinBox(parent)
{
    setDecimals(decimals);
    setRange(minimum, maximum);
    setSingleStep(step);
    setAccelerated(true);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void NumberSpinBox::display(double value)
{
    // QDoubleSpinBox keeps its value rounded to its decimals; compare what it would keep.
    const double shown = QString::number(value, 'f', decimals()).toDouble();
    if (shown == this->value())
        return;
    const QSignalBlocker blocker(this);
    setValue(value);
}

QString NumberSpinBox::textFromValue(double value) const
{
    QString text = locale().toString(value, 'f', decimals());
    text.remove(locale().groupSeparator());
    const QString point = locale().decimalPoint();
    if (text.contains(point)) {
        while (text.endsWith(QLatin1Char('0')))
            text.chop(1);
        if (text.endsWith(point))
            text.chop(point.size());
    }
    if (text == QLatin1String("-0"))
        text = QStringLiteral("0");
    return text;
}

QSize NumberSpinBox::sizeHint() const
{
    // Qt sizes the field for its minimum and maximum, which have no decimals; a value such
    // as -1533.418945 needs more room (in a narrow panel, the minimum size is Qt's).
    QSize size = QDoubleSpinBox::sizeHint();
    const auto metrics = fontMetrics();
    const QString widest =
        prefix() + QStringLiteral("-8888.") + QString(std::min(decimals(), 6), QLatin1Char('8')) + suffix();
    const QString sized = prefix() + textFromValue(minimum()) + suffix();
    const int extra = metrics.horizontalAdvance(widest) - metrics.horizontalAdvance(sized);
    if (extra > 0)
        size.rwidth() += extra;
    return size;
}

QSize NumberSpinBox::minimumSizeHint() const
{
    // In a narrow panel a field may shrink to a short number's width (Qt allows for the
    // longest of the minimum and maximum, -100000000).
    QSize size = QDoubleSpinBox::minimumSizeHint();
    const auto metrics = fontMetrics();
    const int spare = metrics.horizontalAdvance(prefix() + textFromValue(minimum()) + suffix()) -
                      metrics.horizontalAdvance(prefix() + QStringLiteral("-888.8") + suffix());
    if (spare > 0)
        size.rwidth() -= spare;
    return size;
}

NameChooser::NameChooser(const QString& noneText, QWidget* parent) : QComboBox(parent), noneText_(noneText)
{
    setEditable(true);
    // A typed name is the feature's value, not a new entry of the list.
    setInsertPolicy(QComboBox::NoInsert);
    setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    setMinimumContentsLength(10);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    if (auto* completer = this->completer())
        completer->setCaseSensitivity(Qt::CaseSensitive);  // names are case-sensitive
    if (!noneText_.isEmpty())
        addItem(noneText_);
    connect(this, &QComboBox::currentTextChanged, this, [this] {
        updateMark();
        if (!updating_)
            emit nameEdited(name());
    });
    updateMark();
}

void NameChooser::setNames(const QStringList& names)
{
    if (names == names_ && count() == names.size() + (noneText_.isEmpty() ? 0 : 1))
        return;
    names_ = names;
    const QString shown = currentText();
    updating_ = true;
    clear();
    if (!noneText_.isEmpty())
        addItem(noneText_);
    addItems(names);
    setCurrentIndex(findText(shown, Qt::MatchFixedString | Qt::MatchCaseSensitive));
    if (currentText() != shown)
        setEditText(shown);
    updating_ = false;
    updateMark();
}

void NameChooser::setName(const QString& name)
{
    const QString shown = name.isEmpty() && !noneText_.isEmpty() ? noneText_ : name;
    if (currentText() == shown)
        return;
    updating_ = true;
    setCurrentIndex(findText(shown, Qt::MatchFixedString | Qt::MatchCaseSensitive));
    if (currentText() != shown)
        setEditText(shown);
    updating_ = false;
    updateMark();
}

QString NameChooser::name() const
{
    const QString text = currentText();
    return !noneText_.isEmpty() && text == noneText_ ? QString() : text;
}

void NameChooser::setMarksUnknown(bool marks)
{
    marksUnknown_ = marks;
    updateMark();
}

bool NameChooser::isUnknown() const
{
    const QString shown = name();
    return marksUnknown_ && (shown.isEmpty() ? noneText_.isEmpty() : !names_.contains(shown));
}

// The mark is on the line edit, so that the combo box keeps the tooltip its editor gave it.
void NameChooser::updateMark()
{
    auto* edit = lineEdit();
    if (!edit)
        return;
    const bool unknown = isUnknown();
    edit->setToolTip(unknown ? (name().isEmpty() ? tr("A name is needed here")
                                                 : tr("'%1' is not one of the names in the list").arg(name()))
                             : QString());
    if (property("unknown").isValid() && property("unknown").toBool() == unknown)
        return;  // restyling on every key would be slow
    setProperty("unknown", unknown);
    edit->setStyleSheet(unknown ? QStringLiteral("color: #c62828;") : QString());
}

DiagnosticsLabel::DiagnosticsLabel(QWidget* parent) : QLabel(parent)
{
    setWordWrap(true);
    setTextFormat(Qt::RichText);
    setTextInteractionFlags(Qt::TextSelectableByMouse);
    setContentsMargins(4, 4, 4, 4);
    hide();
}

void DiagnosticsLabel::showDiagnostics(const std::vector<const Diagnostic*>& diagnostics)
{
    // A few lines at most: the Diagnostics panel has them all.
    constexpr std::size_t shown = 5;
    QStringList lines;
    for (std::size_t i = 0; i < diagnostics.size() && i < shown; ++i) {
        const bool error = diagnostics[i]->severity == Severity::Error;
        lines << QStringLiteral("<span style=\"color:%1\"><b>%2</b> %3</span>")
                     .arg(error ? QStringLiteral("#c62828") : QStringLiteral("#a15c00"),
                          error ? tr("Error:") : tr("Warning:"),
                          toQString(diagnostics[i]->message).toHtmlEscaped());
    }
    if (diagnostics.size() > shown)
        lines << tr("and %1 more in the Diagnostics panel").arg(diagnostics.size() - shown);
    const QString text = lines.join(QStringLiteral("<br>"));
    if (text != this->text())
        setText(text);
    setVisible(!lines.isEmpty());
}

QVBoxLayout* layOutEditor(QWidget* editor, DiagnosticsLabel* diagnostics)
{
    auto* outer = new QVBoxLayout(editor);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->setSpacing(0);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* content = new QWidget;
    auto* layout = new QVBoxLayout(content);
    scroll->setWidget(content);
    outer->addWidget(scroll, 1);
    auto* bottom = new QVBoxLayout;
    bottom->setContentsMargins(6, 0, 6, 6);
    bottom->addWidget(diagnostics);
    outer->addLayout(bottom);
    return layout;
}

void setUpForm(QFormLayout* form)
{
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
}

QLineEdit* createNameField(const QString& objectName)
{
    auto* edit = new QLineEdit;
    edit->setObjectName(objectName);
    edit->setReadOnly(true);
    edit->setToolTip(tr("Rename it with Rename... under the list (F2): every reference follows."));
    return edit;
}

QBoxLayout* tripleRow(NumberSpinBox* x, NumberSpinBox* y, NumberSpinBox* z)
{
    auto* row = new QHBoxLayout;
    row->setContentsMargins(0, 0, 0, 0);
    const QString labels[] = {tr("X"), tr("Y"), tr("Z")};
    NumberSpinBox* fields[] = {x, y, z};
    for (int i = 0; i < 3; ++i) {
        auto* label = new QLabel(labels[i]);
        label->setBuddy(fields[i]);
        row->addWidget(label);
        row->addWidget(fields[i], 1);
        if (i < 2)
            row->addSpacing(6);
    }
    return row;
}

void createTriple(NumberSpinBox* (&fields)[3], const QString& prefix, double range, int decimals, double step)
{
    const char* axes[] = {"X", "Y", "Z"};
    for (int i = 0; i < 3; ++i) {
        fields[i] = new NumberSpinBox(-range, range, decimals, step);
        fields[i]->setObjectName(prefix + QLatin1String(axes[i]));
    }
}

QStringList featureNames(const SmartObject& object, FeatureKind kind)
{
    QStringList names;
    for (std::size_t i = 0; i < featureCount(object, kind); ++i) {
        const auto name = toQString(featureName(object, kind, i));
        if (!names.contains(name))
            names << name;
    }
    return names;
}

void setTextIfChanged(QLineEdit* edit, const QString& text)
{
    if (edit->text() != text)
        edit->setText(text);
}

void setCheckedIfChanged(QAbstractButton* button, bool checked)
{
    if (button->isChecked() != checked)
        button->setChecked(checked);
}

void setCurrentIndexIfChanged(QComboBox* combo, int index)
{
    if (combo->currentIndex() != index)
        combo->setCurrentIndex(index);
}

}  // namespace somod::editor
