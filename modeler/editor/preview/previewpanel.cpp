#include "previewpanel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include "document.h"
#include "planmonitor.h"
#include "somod/formats/fileio.h"
#include "objectview.h"

namespace somod::editor {

PreviewPanel::PreviewPanel(view::ObjectView* view, QWidget* parent) : QWidget(parent), view_(view)
{
    setObjectName("previewPanel");
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    actors_ = new QSpinBox(this);
    actors_->setObjectName("previewActors");
    actors_->setRange(0, PreviewSession::maxActors);
    actors_->setValue(1);
    form->addRow(tr("Test actors"), actors_);
    who_ = new QComboBox(this);
    who_->setObjectName("previewWho");
    form->addRow(tr("Performed by"), who_);
    interactions_ = new QComboBox(this);
    interactions_->setObjectName("previewInteractions");
    form->addRow(tr("Interaction"), interactions_);
    layout->addLayout(form);
    auto* askButton = new QPushButton(tr("Ask"), this);
    askButton->setObjectName("previewAsk");
    layout->addWidget(askButton);
    auto* buttons = new QHBoxLayout;
    play_ = new QPushButton(tr("Play"), this);
    play_->setObjectName("previewPlay");
    play_->setCheckable(true);
    auto* stepButton = new QPushButton(tr("Step"), this);
    stepButton->setObjectName("previewStep");
    stepButton->setToolTip(tr("On to the next instruction a plan thread runs"));
    auto* frameButton = new QPushButton(tr("Next frame"), this);
    frameButton->setObjectName("previewNextFrame");
    auto* restartButton = new QPushButton(tr("Restart"), this);
    restartButton->setObjectName("previewRestart");
    buttons->addWidget(play_);
    buttons->addWidget(stepButton);
    buttons->addWidget(frameButton);
    buttons->addWidget(restartButton);
    layout->addLayout(buttons);
    frame_ = new QSlider(Qt::Horizontal, this);
    frame_->setObjectName("previewFrame");
    frame_->setRange(0, 0);
    frameLabel_ = new QLabel(this);
    layout->addWidget(frame_);
    layout->addWidget(frameLabel_);
    status_ = new QLabel(this);
    status_->setObjectName("previewStatus");
    status_->setWordWrap(true);
    layout->addWidget(status_);
    auto* files = new QHBoxLayout;
    auto* saveButton = new QPushButton(tr("Save as scenario..."), this);
    saveButton->setObjectName("previewSave");
    auto* loadButton = new QPushButton(tr("Load..."), this);
    loadButton->setObjectName("previewLoad");
    files->addWidget(saveButton);
    files->addWidget(loadButton);
    layout->addLayout(files);
    layout->addStretch(1);
    connect(saveButton, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save the preview as a scenario"), {},
                                                          tr("Scenarios (*.json)"));
        QString error;
        if (!path.isEmpty() && !saveTo(path, error))
            status_->setText(error);
    });
    connect(loadButton, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load a preview"), {}, tr("Scenarios (*.json)"));
        QString error;
        if (!path.isEmpty() && !loadFrom(path, error))
            status_->setText(error);
    });

    monitor_ = new PlanMonitor(this);
    timer_ = new QTimer(this);
    timer_->setInterval(40);  // the scenario's 25 frames a second
    connect(timer_, &QTimer::timeout, this, &PreviewPanel::step);
    connect(actors_, &QSpinBox::valueChanged, this, [this](int count) {
        pause();
        session_.setActorCount(count);
        refreshChoices();
        show();
    });
    connect(who_, &QComboBox::activated, this, [this](int index) { aloneChosen_ = index == 0; });
    connect(askButton, &QPushButton::clicked, this, &PreviewPanel::ask);
    connect(play_, &QPushButton::toggled, this, [this](bool on) { on ? play() : pause(); });
    connect(stepButton, &QPushButton::clicked, this, [this] {
        pause();
        stepInstruction();
    });
    connect(frameButton, &QPushButton::clicked, this, [this] {
        pause();
        step();
    });
    connect(restartButton, &QPushButton::clicked, this, &PreviewPanel::restart);
    connect(frame_, &QSlider::valueChanged, this, [this](int frame) {
        if (!seeking_)
            seek(frame);
    });
    // A test actor dragged in the view: its feet went from where it stands now to `feet`; it
    // starts as far from where it started, and the preview plays again to the same frame.
    connect(view_, &view::ObjectView::actorMoved, this, [this](std::size_t actor, QVector3D feet) {
        const auto* player = session_.player();
        if (!player || actor >= std::size_t(session_.actorCount()))
            return;
        const runtime::Vector now = player->scene().user(std::uint32_t(actor)).position();
        const auto moved = session_.scenario().actors[actor];
        const runtime::Vector start =
            moved.position + runtime::Vector(double(feet.x()) - now.x(), 0, double(feet.z()) - now.z());
        session_.moveActor(actor, start);
        show();
        status_->setText(tr("%1 moved to (%2, %3)")
                             .arg(QString::fromStdString(moved.name))
                             .arg(start.x(), 0, 'f', 0)
                             .arg(start.z(), 0, 'f', 0));
    });
}

void PreviewPanel::setDocument(Document* document)
{
    if (document_)
        disconnect(document_, nullptr, this, nullptr);
    pause();
    document_ = document;
    session_ = PreviewSession();
    monitor_->clear();
    if (document_) {
        // After the view has put the edit in (it connected first), the preview plays it again.
        connect(document_, &Document::changed, this, [this] { reload(); });
        reload();
        session_.setActorCount(actors_->value());
    }
    refreshChoices();
    show();
}

void PreviewPanel::reload()
{
    if (!document_)
        return;
    std::vector<Diagnostic> errors;
    if (!session_.setObject(document_->object(), document_->fileName().toStdString(), errors)) {
        pause();
        status_->setText(tr("Paused: the object is not valid (%1)")
                             .arg(errors.empty() ? QString() : QString::fromStdString(errors.front().message)));
        return;
    }
    status_->clear();
    refreshChoices();
    show();
}

void PreviewPanel::refreshChoices()
{
    const QString chosenWho = who_->currentText();
    const QString chosen = interactions_->currentText();
    {
        const QSignalBlocker blockWho(who_);
        who_->clear();
        who_->addItem(tr("(none: the object alone)"));
        for (int a = 0; a < session_.actorCount(); ++a)
            who_->addItem(tr("test%1").arg(a + 1));
        // The first test actor unless the designer chose another, or the object alone.
        const int at = who_->findText(chosenWho);
        who_->setCurrentIndex(at > 0 || (at == 0 && aloneChosen_) ? at : std::min(1, who_->count() - 1));
    }
    const QSignalBlocker block(interactions_);
    interactions_->clear();
    if (const auto* player = session_.player())
        for (const auto name : player->scene().interactions(0))
            interactions_->addItem(QString::fromUtf8(name.data(), qsizetype(name.size())));
    const int at = interactions_->findText(chosen);
    if (at >= 0)
        interactions_->setCurrentIndex(at);
}

bool PreviewPanel::ask()
{
    if (interactions_->currentIndex() < 0)
        return false;
    const std::optional<std::size_t> actor =
        who_->currentIndex() > 0 ? std::optional<std::size_t>(std::size_t(who_->currentIndex() - 1)) : std::nullopt;
    std::string error;
    if (!session_.ask(actor, interactions_->currentText().toStdString(), error)) {
        status_->setText(QString::fromStdString(error));
        return false;
    }
    status_->setText(tr("%1 asked for %2 at frame %3").arg(who_->currentText(), interactions_->currentText()).arg(session_.frame()));
    return true;
}

void PreviewPanel::play()
{
    timer_->start();
    const QSignalBlocker block(play_);
    play_->setChecked(true);
    play_->setText(tr("Pause"));
}

void PreviewPanel::pause()
{
    timer_->stop();
    const QSignalBlocker block(play_);
    play_->setChecked(false);
    play_->setText(tr("Play"));
}

bool PreviewPanel::playing() const
{
    return timer_->isActive();
}

void PreviewPanel::step()
{
    session_.step();
    stopAtBreakpoint();
    show();
}

void PreviewPanel::stepInstruction()
{
    const int frames = session_.stepToInstruction();
    if (!stopAtBreakpoint()) {
        const auto& executed = session_.record().lastExecuted();
        status_->setText(executed.empty() ? tr("%n frame(s) on: no thread ran an instruction", nullptr, frames)
                                          : tr("%n frame(s) on, to frame %1", nullptr, frames).arg(session_.frame()));
    }
    show();
}

bool PreviewPanel::stopAtBreakpoint()
{
    const auto* player = session_.player();
    if (!player)
        return false;
    for (const auto& executed : session_.record().lastExecuted()) {
        const int behavior = int(executed.behavior), instruction = int(executed.instruction);
        if (!monitor_->hasBreakpoint(behavior, instruction))
            continue;
        pause();
        const auto& model = player->scene().instance(0).definition().model();
        const auto& b = model.behaviors[executed.behavior];
        status_->setText(tr("Paused at the breakpoint on %1, instruction %2 (%3), frame %4")
                             .arg(QString::fromStdString(b.name))
                             .arg(instruction + 1)
                             .arg(QString::fromStdString(b.plan[executed.instruction].name))
                             .arg(session_.frame()));
        emit breakpointHit(behavior, instruction);
        return true;
    }
    return false;
}

void PreviewPanel::updateMonitor()
{
    std::vector<PlanMonitor::Thread> threads;
    if (const auto* player = session_.player()) {
        const auto& rows = session_.record().requests();
        for (const auto& state : player->scene().threadStates()) {
            if (state.instance != 0)
                continue;
            PlanMonitor::Thread thread;
            thread.behavior = int(state.behavior);
            thread.instruction = int(state.instruction);
            thread.label = state.request < rows.size() ? QString::fromStdString(rows[state.request].label)
                                                       : tr("object control");
            thread.waiting = QString::fromUtf8(state.waitingFor.data(), qsizetype(state.waitingFor.size()));
            threads.push_back(std::move(thread));
        }
    }
    monitor_->setThreads(std::move(threads));
}

std::vector<Diagnostic> PreviewPanel::reports() const
{
    std::vector<Diagnostic> out;
    const auto& record = session_.record();
    for (const auto& event : record.events()) {
        if (event.kind == PreviewRecord::Event::Kind::Reach && !event.error)
            continue;  // a gesture that came close enough is no news
        Diagnostic d;
        d.severity = event.error ? Severity::Error : Severity::Warning;
        d.file = document_ ? document_->fileName().toStdString() : std::string();
        d.message = "preview, frame " + std::to_string(event.frame) + ": " + record.describe(event);
        if (event.behavior != PreviewRecord::none) {
            d.subject.kind = FeatureKind::Behavior;
            d.subject.index = int(event.behavior);
            d.subject.instruction = event.instruction != PreviewRecord::none ? int(event.instruction) : -1;
        }
        out.push_back(std::move(d));
    }
    return out;
}

void PreviewPanel::seek(std::int64_t frame)
{
    session_.seek(frame);
    show();
}

void PreviewPanel::restart()
{
    pause();
    session_.restart();
    refreshChoices();
    show();
}

bool PreviewPanel::saveTo(const QString& path, QString& error)
{
    if (!session_.player()) {
        error = tr("nothing to save: the object is not valid");
        return false;
    }
    const Document* document = document_.data();
    if (!document || document->fileName().isEmpty()) {
        error = tr("save the object first: the scenario names its file");
        return false;
    }
    const std::filesystem::path file = path.toStdString();
    std::string why;
    if (!writeFileAtomically(file, runtime::writeScenario(session_.scenario(), std::filesystem::absolute(file).parent_path()),
                             why)) {
        error = QString::fromStdString(why);
        return false;
    }
    // The scenario names the object's file: what `sotool play` plays is the object as saved.
    status_->setText(document->isModified()
                         ? tr("Saved %1; the object has unsaved edits, which it plays only once they are saved").arg(path)
                         : tr("Saved %1").arg(path));
    return true;
}

bool PreviewPanel::loadFrom(const QString& path, QString& error)
{
    DiagnosticSink sink(path.toStdString());
    const auto scenario = runtime::readScenario(path.toStdString(), sink);
    std::string why;
    if (!scenario) {
        error = sink.diagnostics().empty() ? tr("cannot read %1").arg(path)
                                           : QString::fromStdString(sink.diagnostics().front().toString());
        return false;
    }
    pause();
    if (!session_.load(*scenario, why)) {
        error = QString::fromStdString(why);
        return false;
    }
    {
        const QSignalBlocker block(actors_);
        actors_->setValue(session_.actorCount());
    }
    refreshChoices();
    show();
    status_->setText(tr("Loaded %1: %2 request(s), frame %3").arg(path).arg(session_.requests().size()).arg(session_.frame()));
    return true;
}

QString PreviewPanel::status() const
{
    return status_->text();
}

void PreviewPanel::show()
{
    const auto* player = session_.player();
    view_->showSimulation(player ? &player->scene() : nullptr, session_.generation());
    const QSignalBlocker block(frame_);
    seeking_ = true;
    frame_->setRange(0, int(session_.furthest()));
    frame_->setValue(int(session_.frame()));
    seeking_ = false;
    frameLabel_->setText(tr("frame %1 of %2").arg(session_.frame()).arg(session_.furthest()));
    updateMonitor();
    const auto events = session_.record().events().size();
    if (events != reported_ || session_.generation() != reportedGeneration_) {
        const bool news = events != reported_ || events > 0;
        reported_ = events;
        reportedGeneration_ = session_.generation();
        if (news)
            emit reportsChanged();
    }
    // The interactions offered change with the object's state.
    if (player) {
        QStringList offered, listed;
        for (const auto name : player->scene().interactions(0))
            offered << QString::fromUtf8(name.data(), qsizetype(name.size()));
        for (int i = 0; i < interactions_->count(); ++i)
            listed << interactions_->itemText(i);
        if (offered != listed)
            refreshChoices();
    }
    emit changed();
}

}  // namespace somod::editor
