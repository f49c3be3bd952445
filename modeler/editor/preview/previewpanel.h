#pragma once

#include <QPointer>
#include <QWidget>

#include "previewsession.h"

class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;
class QTimer;

namespace somod::view {
class ObjectView;
}

namespace somod::editor {

class Document;
class PlanMonitor;

// The Preview dock (issue 15, first part; docs/modeler.md "Preview"): rehearse the object being
// edited with test actors. Choose 0 to 5 actors, ask for an interaction (the list shows what the
// object offers now) by an actor or by none, Play, Pause, Step, Restart; the frame slider goes to
// any frame played (the preview plays again from frame 0 to go back). The 3D view shows the
// actors performing, through the runtime and soview's drawing. An edit while previewing applies
// at once: the object is compiled anew and played again to the same frame with the same
// requests; an edit that makes it invalid pauses the preview and says why.
class PreviewPanel final : public QWidget {
    Q_OBJECT
public:
    explicit PreviewPanel(view::ObjectView* view, QWidget* parent = nullptr);

    void setDocument(Document* document);
    PreviewSession& session() { return session_; }
    // The live monitor the behavior editor draws: where the threads are, the breakpoints.
    PlanMonitor* monitor() const { return monitor_; }
    void play();
    void pause();
    bool playing() const;
    // One frame on (the Next frame button); frames on to the next instruction a thread runs
    // (Step). Playing or stepping onto a breakpoint pauses there.
    void step();
    void stepInstruction();
    void seek(std::int64_t frame);
    void restart();
    // Asks for the interaction chosen in the list by the actor chosen (the panel's Ask button).
    bool ask();
    QString status() const;
    // The preview as a scenario file `sotool play` replays, and one read back; false with the reason.
    bool saveTo(const QString& path, QString& error);
    bool loadFrom(const QString& path, QString& error);
    // What the runtime reported so far (reach errors, requests unavailable or failed, notes),
    // each about the instruction it comes from where known, for the diagnostics panel.
    std::vector<Diagnostic> reports() const;

signals:
    // The preview shows another frame or another simulation (the timeline follows).
    void changed();
    // The runtime's reports changed (reports()).
    void reportsChanged();
    // Play or Step stopped at the breakpoint on (behavior, instruction).
    void breakpointHit(int behavior, int instruction);

private:
    void reload();
    void show();
    void refreshChoices();
    // After a frame played by Play or Step: pauses at a breakpoint the frame ran onto.
    bool stopAtBreakpoint();
    void updateMonitor();

    QPointer<Document> document_;
    view::ObjectView* view_;
    PreviewSession session_;
    QTimer* timer_ = nullptr;
    QSpinBox* actors_ = nullptr;
    QComboBox* who_ = nullptr;
    QComboBox* interactions_ = nullptr;
    QPushButton* play_ = nullptr;
    QSlider* frame_ = nullptr;
    QLabel* frameLabel_ = nullptr;
    QLabel* status_ = nullptr;
    PlanMonitor* monitor_ = nullptr;
    std::size_t reported_ = 0;          // events in the reports last sent
    std::uint64_t reportedGeneration_ = 0;
    bool seeking_ = false;
    bool aloneChosen_ = false;  // the designer chose "the object alone"
};

}  // namespace somod::editor
