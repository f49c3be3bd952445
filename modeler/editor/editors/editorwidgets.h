#pragma once

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QStringList>
#include <string>
#include <vector>

#include "../edits.h"

class QAbstractButton;
class QBoxLayout;
class QFormLayout;
class QLineEdit;
class QVBoxLayout;

namespace somod::editor {

// The widgets and helpers the feature editors share.

inline QString toQString(const std::string& text)
{
    return QString::fromStdString(text);
}

// A number field that shows as few decimals as the value needs (12.5, not 12.500000), so
// that values from files keep their precision and typed ones read naturally.
class NumberSpinBox final : public QDoubleSpinBox {
    Q_OBJECT
public:
    explicit NumberSpinBox(QWidget* parent = nullptr);
    NumberSpinBox(double minimum, double maximum, int decimals, double step, QWidget* parent = nullptr);

    // Shows `value` when it is not already shown: no signal, and no reset of what is typed.
    void display(double value);
    QString textFromValue(double value) const override;
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;
};

// An editable combo box of feature names: it lists the object's names, accepts a name that
// does not exist yet (and marks it), and may offer an entry standing for no name.
class NameChooser final : public QComboBox {
    Q_OBJECT
public:
    // `noneText` ("(root)", "(none)") is the entry for the empty name; empty: there is none.
    explicit NameChooser(const QString& noneText = {}, QWidget* parent = nullptr);

    // The names to offer; what is shown stays.
    void setNames(const QStringList& names);
    // Shows `name` (the none entry for an empty name) when it is not already shown.
    void setName(const QString& name);
    // The name shown; empty for the none entry.
    QString name() const;
    // Whether a name missing from the list is marked (red, with a tooltip); on by default.
    void setMarksUnknown(bool marks);
    bool isUnknown() const;

signals:
    // The user typed or chose a name (not emitted by setNames or setName).
    void nameEdited(const QString& name);

private:
    void updateMark();

    QString noneText_;
    QStringList names_;
    bool updating_ = false;
    bool marksUnknown_ = true;
};

// The diagnostics about one feature, at the bottom of its editor: errors red, warnings amber.
class DiagnosticsLabel final : public QLabel {
    Q_OBJECT
public:
    explicit DiagnosticsLabel(QWidget* parent = nullptr);
    void showDiagnostics(const std::vector<const Diagnostic*>& diagnostics);
};

// Lays out an editor: its fields in a scroll area, `diagnostics` under it. Returns the
// layout the fields go in.
QVBoxLayout* layOutEditor(QWidget* editor, DiagnosticsLabel* diagnostics);

// Fields grow; in a narrow panel a field goes under its label.
void setUpForm(QFormLayout* form);

// The feature's name, read-only: renaming is the main window's Rename, which updates every
// reference.
QLineEdit* createNameField(const QString& objectName);

// Three number fields in a row, labelled X, Y, Z.
QBoxLayout* tripleRow(NumberSpinBox* x, NumberSpinBox* y, NumberSpinBox* z);
// Number fields for x, y and z named `prefix` + X, Y, Z.
void createTriple(NumberSpinBox* (&fields)[3], const QString& prefix, double range, int decimals, double step);

// The distinct names of the features of `kind`, in their order.
QStringList featureNames(const SmartObject& object, FeatureKind kind);

// Setters that change nothing (and emit nothing) when the widget already shows the value.
void setTextIfChanged(QLineEdit* edit, const QString& text);
void setCheckedIfChanged(QAbstractButton* button, bool checked);
void setCurrentIndexIfChanged(QComboBox* combo, int index);

// Replaces feature `index` of `Kind` with a copy changed by `change`: one undo step, merged
// with the previous edit of the same field (`key`).
template <FeatureKind Kind, typename Change>
void editFeature(Document* document, int index, const QString& text, MergeKey key, Change&& change)
{
    if (index < 0)
        return;
    auto feature = featureList<Kind>(document->object())[static_cast<std::size_t>(index)];
    change(feature);
    changeFeature<Kind>(document, index, std::move(feature), text, key);
}

}  // namespace somod::editor
