#pragma once

#include <QMenu>
#include <QWidget>
#include <vector>

#include "planmodel.h"
#include "somod/common/catalog.h"

class QGridLayout;
class QLabel;
class QPushButton;

namespace somod::editor {

// The instruction catalog as a menu of submenus by group (thesis figure 4.9's menu buttons).
// Each entry shows the instruction's parameters and its help as a tooltip.
class CatalogMenu final : public QMenu {
    Q_OBJECT
public:
    explicit CatalogMenu(const QString& objectName, QWidget* parent = nullptr);

    // The translated title of a group of the catalog.
    static QString groupTitle(InstructionGroup group);

signals:
    void instructionChosen(const QString& name);
    // The pointer is on an entry (empty: on none), so that a help pane can follow it.
    void instructionHovered(const QString& name);
};

// A diagnostic as a line of rich text: "Error: message" with the severity in colour.
QString diagnosticHtml(bool error, const QString& message);

// The widgets that edit one instruction: a menu button that chooses the instruction and a
// chooser per parameter that offers the object's names of the parameter's kind, each
// marked with the diagnostics about it, and the instruction's diagnostics below.
class InstructionForm final : public QWidget {
    Q_OBJECT
public:
    explicit InstructionForm(QWidget* parent = nullptr);

    // Shows `instruction` (null: none) of a plan of `object`, with its diagnostics. Widgets
    // whose value is already shown are left alone, so that typing is not disturbed.
    void setInstruction(const Instruction* instruction, const SmartObject& object,
                        const std::vector<InstructionMark>& marks);

    QPushButton* instructionButton() const { return instructionButton_; }
    CatalogMenu* instructionMenu() const { return menu_; }
    int parameterCount() const { return static_cast<int>(rows_.size()); }
    // The chooser of argument `argument` ("param0", ...), null when there is none.
    QWidget* parameterEditor(int argument) const;

signals:
    void instructionChosen(const QString& name);
    void argumentEdited(int argument, const QString& text);

private:
    struct Row {
        QLabel* label = nullptr;
        QWidget* editor = nullptr;
        QLabel* mark = nullptr;
        const ParamSpec* param = nullptr;  // null: an argument the catalog does not expect
    };
    void rebuild(const InstructionSpec* spec, std::size_t count);
    QWidget* createEditor(int argument, const ParamSpec* param);
    void showChoices(const Row& row, const QStringList& items);
    void showValue(const Row& row, const QString& text);

    QPushButton* instructionButton_;
    CatalogMenu* menu_;
    QGridLayout* grid_;
    QLabel* noParameters_;
    QLabel* diagnostics_;
    std::vector<Row> rows_;
    QString builtFor_;
    bool built_ = false;
};

}  // namespace somod::editor
