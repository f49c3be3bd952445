#pragma once

#include <QAbstractListModel>
#include <QStyledItemDelegate>
#include <optional>
#include <vector>

#include "../document.h"

class QMimeData;

namespace somod::editor {

class PlanMonitor;

// A diagnostic about an instruction, and which of its arguments (-1: the instruction).
struct InstructionMark {
    int argument = -1;
    bool error = false;
    QString message;
};

// The plan of one behavior as a list, one row per instruction, with its If depth and its
// diagnostics. It reads the document and never changes it: drops become requests that the
// behavior editor turns into undo steps.
class PlanModel final : public QAbstractListModel {
    Q_OBJECT
public:
    // BreakpointRole: a breakpoint is set there; ThreadsRole: the preview's threads there (their
    // labels), both from the monitor.
    enum Role { DepthRole = Qt::UserRole + 1, NameRole, ArgumentsRole, ErrorRole, BreakpointRole, ThreadsRole };

    explicit PlanModel(Document* document, QObject* parent = nullptr);
    // The preview's live monitor (null: none); its changes repaint the rows.
    void setMonitor(PlanMonitor* monitor);

    // Loads behavior `behavior` (-1: none) as the document holds it now, with its diagnostics.
    void load(int behavior);
    int behavior() const { return behavior_; }
    const std::vector<Instruction>& plan() const { return plan_; }
    const std::vector<InstructionMark>& marks(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    Qt::DropActions supportedDropActions() const override;
    QStringList mimeTypes() const override;
    QMimeData* mimeData(const QModelIndexList& indexes) const override;
    bool dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                      const QModelIndex& parent) override;

signals:
    // A drag of `rows` of this very plan dropped before row `to`.
    void moveRequested(const std::vector<int>& rows, int to);
    // Instructions from elsewhere (another behavior, another program) dropped before `row`.
    void insertRequested(const std::vector<somod::Instruction>& instructions, int row);

private:
    Document* document_;
    PlanMonitor* monitor_ = nullptr;
    int behavior_ = -1;
    std::vector<Instruction> plan_;
    std::vector<int> depths_;
    std::vector<std::vector<InstructionMark>> marks_;
};

// Draws a plan row as the file reads: the preview's gutter (a breakpoint's red dot, an arrow
// where a thread is), the diagnostic icon, the instruction number, the If indentation, the
// instruction name in bold and its parameters.
class PlanDelegate final : public QStyledItemDelegate {
    Q_OBJECT
public:
    using QStyledItemDelegate::QStyledItemDelegate;
    // The gutter's width in `view`: a click there toggles a breakpoint.
    static int gutterWidth(const QWidget* view);
    void paint(QPainter* painter, const QStyleOptionViewItem& option, const QModelIndex& index) const override;
    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override;
};

// Instructions on the clipboard or in a drag: the .so text for any program, and our own
// type, which also says which plan and rows they came from (so a drop knows a move).
inline constexpr char instructionsMimeType[] = "application/x-somod-instructions";
QMimeData* instructionsMimeData(const std::vector<Instruction>& instructions, const QString& source = {});
// The instructions `data` holds, ours or .so text; nothing when it holds none.
std::optional<std::vector<Instruction>> instructionsFromMimeData(const QMimeData* data);
bool mayHoldInstructions(const QMimeData* data);

}  // namespace somod::editor
