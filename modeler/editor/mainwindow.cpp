#include "mainwindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QListView>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSplitter>
#include <QScrollArea>
#include <QStackedWidget>
#include <QStyle>
#include <QToolBar>
#include <QToolButton>
#include <QUndoView>
#include <QVBoxLayout>

#include "descriptioneditor.h"
#include "diagnosticspanel.h"
#include "edits.h"
#include "editors/behavioreditor.h"
#include "editors/featureeditor.h"
#include "featurelistmodel.h"
#include "objectview.h"
#include "previewpanel.h"
#include "previewtimeline.h"
#include "recovery.h"
#include "somod/common/names.h"
#include "somod/common/references.h"
#include "somod/common/version.h"
#include "somod/formats/registry.h"

namespace somod::editor {
namespace {

constexpr int descriptionRow = 0;  // the kinds list: Description, then the eight kinds
constexpr int maxRecentFiles = 8;

int rowOf(FeatureKind kind)
{
    return static_cast<int>(kind) + 1;
}

QString fileFilter()
{
    QStringList patterns;
    QStringList filters;
    for (const auto& format : FormatRegistry::builtin().formats()) {
        QStringList own;
        for (const auto extension : format->extensions())
            own << "*" + QString::fromUtf8(extension.data(), static_cast<qsizetype>(extension.size()));
        patterns << own;
        filters << QString::fromUtf8(format->displayName().data(), static_cast<qsizetype>(format->displayName().size())) +
                       " (" + own.join(' ') + ")";
    }
    return QObject::tr("Smart objects (%1)").arg(patterns.join(' ')) + ";;" + filters.join(";;");
}

}  // namespace

QIcon applicationIcon()
{
    QIcon icon;
    for (const auto& file : QDir(":/icons").entryInfoList({"somod-*.png"}))
        icon.addFile(file.filePath());  // each at its own size
    return icon;
}

QString aboutText()
{
    return QObject::tr("<h3>somod %1</h3>"
                       "<p>The smart object modeler: doors, desks, lifts and machines that carry everything a "
                       "virtual human needs to use them, their parts and movements, where to stand, where to put "
                       "the hand, and their interaction plans.</p>"
                       "<p>After M. Kallmann, <i>Object Interaction in Real-Time Virtual Environments</i>, "
                       "EPFL 2001.</p>")
        .arg(QString::fromUtf8(somod::version));
}

MainWindow::MainWindow(const QString& recoveryFolder, QWidget* parent)
    : QMainWindow(parent), recovery_(std::make_unique<Recovery>(recoveryFolder))
{
    setObjectName("MainWindow");
    setWindowIcon(applicationIcon());
    document_ = std::make_unique<Document>();

    kinds_ = new QListWidget;
    kinds_->setObjectName("kinds");
    kinds_->addItem(tr("Description"));
    for (const auto kind : allFeatureKinds)
        kinds_->addItem(kindName(kind, true));
    kinds_->setMinimumWidth(kinds_->sizeHintForColumn(0) + 2 * kinds_->frameWidth() + 16);

    lists_ = new QStackedWidget;
    editors_ = new QStackedWidget;
    auto* descriptionPlaceholder = new QLabel(tr("The object's name, intent and texts are edited on the right."));
    descriptionPlaceholder->setWordWrap(true);
    lists_->addWidget(descriptionPlaceholder);

    createActions();
    createMenus();
    createDocks();

    auto* splitter = new QSplitter;
    splitter->addWidget(kinds_);
    auto* listPanel = new QWidget;
    auto* listLayout = new QVBoxLayout(listPanel);
    listLayout->setContentsMargins(0, 0, 0, 0);
    listLayout->addWidget(lists_);
    auto* buttons = new QHBoxLayout;
    for (auto* action : {addFeature_, duplicateFeature_, renameFeature_, deleteFeature_, moveUp_, moveDown_}) {
        auto* button = new QToolButton;
        button->setDefaultAction(action);
        button->setToolButtonStyle(Qt::ToolButtonTextOnly);
        buttons->addWidget(button);
    }
    buttons->addStretch();
    listLayout->addLayout(buttons);
    splitter->addWidget(listPanel);
    splitter->addWidget(editors_);
    splitter->setStretchFactor(2, 1);
    splitter->setSizes({170, 280, 700});
    setCentralWidget(splitter);

    setDocument(std::move(document_));
    connect(kinds_, &QListWidget::currentRowChanged, this, &MainWindow::showKind);
    kinds_->setCurrentRow(rowOf(FeatureKind::Part));

    QSettings settings;
    restoreGeometry(settings.value("mainWindow/geometry").toByteArray());
    restoreState(settings.value("mainWindow/state").toByteArray());
    if (!settings.contains("mainWindow/geometry"))
        resize(1500, 900);
    updateRecentMenu();
}

// The editors listen to the document: they go first.
MainWindow::~MainWindow()
{
    delete takeCentralWidget();
}

void MainWindow::createActions()
{
    const auto make = [this](const QString& text, QKeySequence shortcut, const QString& icon, auto slot) {
        auto* action = new QAction(QIcon::fromTheme(icon), text, this);
        if (!shortcut.isEmpty())
            action->setShortcut(shortcut);
        connect(action, &QAction::triggered, this, slot);
        return action;
    };
    newAction_ = make(tr("&New"), QKeySequence::New, "document-new", &MainWindow::newDocument);
    openAction_ = make(tr("&Open..."), QKeySequence::Open, "document-open", &MainWindow::open);
    saveAction_ = make(tr("&Save"), QKeySequence::Save, "document-save", [this] { save(); });
    saveAsAction_ = make(tr("Save &As..."), QKeySequence::SaveAs, "document-save-as", [this] { saveAs(); });
    closeAction_ = make(tr("&Close"), QKeySequence::Close, "document-close", &MainWindow::newDocument);
    quitAction_ = make(tr("&Quit"), QKeySequence::Quit, "application-exit", &QWidget::close);
    addFeature_ = make(tr("Add"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N), "list-add", &MainWindow::addCurrent);
    duplicateFeature_ = make(tr("Duplicate"), QKeySequence(Qt::CTRL | Qt::Key_D), "edit-copy",
                             &MainWindow::duplicateCurrent);
    renameFeature_ = make(tr("Rename..."), QKeySequence(Qt::Key_F2), "edit-rename", &MainWindow::renameCurrent);
    deleteFeature_ = make(tr("Delete"), QKeySequence::Delete, "list-remove", &MainWindow::deleteCurrent);
    moveUp_ = make(tr("Up"), QKeySequence(Qt::ALT | Qt::Key_Up), "go-up", [this] { moveCurrent(-1); });
    moveDown_ = make(tr("Down"), QKeySequence(Qt::ALT | Qt::Key_Down), "go-down", [this] { moveCurrent(1); });
    // QMessageBox::about, with our icon whatever the application's is.
    aboutAction_ = make(tr("&About somod"), QKeySequence(), "help-about", [this] {
        QMessageBox box(this);
        box.setObjectName("aboutBox");
        box.setWindowTitle(tr("About somod"));
        box.setTextFormat(Qt::RichText);
        box.setText(aboutText());
        box.setIconPixmap(applicationIcon().pixmap(64));
        box.exec();
    });
    // The list shortcuts act where the lists are, not while typing in an editor.
    for (auto* action : {addFeature_, duplicateFeature_, deleteFeature_, moveUp_, moveDown_, renameFeature_})
        action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
}

void MainWindow::createMenus()
{
    auto* file = menuBar()->addMenu(tr("&File"));
    file->addActions({newAction_, openAction_});
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    file->addSeparator();
    file->addActions({saveAction_, saveAsAction_, closeAction_});
    file->addSeparator();
    file->addAction(quitAction_);

    auto* edit = menuBar()->addMenu(tr("&Edit"));
    undoAction_ = new QAction(QIcon::fromTheme("edit-undo"), tr("&Undo"), this);
    undoAction_->setShortcut(QKeySequence::Undo);
    redoAction_ = new QAction(QIcon::fromTheme("edit-redo"), tr("&Redo"), this);
    redoAction_->setShortcut(QKeySequence::Redo);
    edit->addActions({undoAction_, redoAction_});
    edit->addSeparator();
    edit->addActions({addFeature_, duplicateFeature_, renameFeature_, deleteFeature_, moveUp_, moveDown_});

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    auto* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(aboutAction_);

    auto* tools = addToolBar(tr("Main"));
    tools->setObjectName("mainToolBar");
    tools->addActions({newAction_, openAction_, saveAction_});
    tools->addSeparator();
    tools->addActions({undoAction_, redoAction_});
    tools->addSeparator();
    tools->addActions({addFeature_, deleteFeature_});
    viewMenu_->addAction(tools->toggleViewAction());
}

void MainWindow::createDocks()
{
    diagnostics_ = new DiagnosticsPanel;
    auto* diagnosticsDock = new QDockWidget(tr("Diagnostics"), this);
    diagnosticsDock->setObjectName("diagnosticsDock");
    diagnosticsDock->setWidget(diagnostics_);
    addDockWidget(Qt::BottomDockWidgetArea, diagnosticsDock);
    connect(diagnostics_, &DiagnosticsPanel::activated, this,
            [this](const Subject& subject) {
                if (subject.known()) {
                    select(subject.kind, subject.index, subject.instruction);
                } else {  // about the object as a whole: its description
                    select(FeatureKind::Part, -1);
                    kinds_->setCurrentRow(descriptionRow);
                }
            });

    undoView_ = new QUndoView;
    undoView_->setEmptyLabel(tr("<opened>"));
    auto* undoDock = new QDockWidget(tr("History"), this);
    undoDock->setObjectName("historyDock");
    undoDock->setWidget(undoView_);
    addDockWidget(Qt::RightDockWidgetArea, undoDock);
    viewMenu_->addActions({diagnosticsDock->toggleViewAction(), undoDock->toggleViewAction()});

    // The 3D view (docs/view.md): a click there selects in the lists, the lists highlight there.
    objectView_ = new view::ObjectView;
    auto* viewDock = new QDockWidget(tr("3D View"), this);
    viewDock->setObjectName("objectViewDock");
    viewDock->setWidget(objectView_);
    addDockWidget(Qt::RightDockWidgetArea, viewDock);
    splitDockWidget(viewDock, undoDock, Qt::Vertical);
    viewMenu_->addAction(viewDock->toggleViewAction());
    auto* views = viewMenu_->addMenu(tr("3D &View"));
    views->addActions(objectView_->viewActions());
    connect(objectView_, &view::ObjectView::picked, this, [this](FeatureKind kind, int index) { select(kind, index); });

    // The preview (issue 15): test actors performing the object's interactions in the 3D view.
    preview_ = new PreviewPanel(objectView_);
    auto* previewDock = new QDockWidget(tr("Preview"), this);
    previewDock->setObjectName("previewDock");
    previewDock->setWidget(preview_);
    addDockWidget(Qt::RightDockWidgetArea, previewDock);
    tabifyDockWidget(undoDock, previewDock);
    viewMenu_->addAction(previewDock->toggleViewAction());
    // Its timeline: a row per request, slot, variable, the commands and events.
    auto* timeline = new PreviewTimeline;
    timeline->setSession(&preview_->session());
    auto* timelineScroll = new QScrollArea;
    timelineScroll->setObjectName("previewTimelineScroll");
    timelineScroll->setWidgetResizable(true);
    timelineScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);  // it zooms and pans itself
    timelineScroll->setWidget(timeline);
    auto* timelineDock = new QDockWidget(tr("Timeline"), this);
    timelineDock->setObjectName("timelineDock");
    timelineDock->setWidget(timelineScroll);
    // Under the lists and the view, beside the diagnostics, as wide as a timeline wants to be.
    addDockWidget(Qt::BottomDockWidgetArea, timelineDock);
    splitDockWidget(diagnosticsDock, timelineDock, Qt::Horizontal);
    resizeDocks({diagnosticsDock, timelineDock}, {1, 2}, Qt::Horizontal);
    resizeDocks({timelineDock}, {260}, Qt::Vertical);
    viewMenu_->addAction(timelineDock->toggleViewAction());
    connect(preview_, &PreviewPanel::changed, timeline, &PreviewTimeline::refresh);
    connect(timeline, &PreviewTimeline::seekRequested, preview_, [this](std::int64_t frame) {
        preview_->pause();
        preview_->seek(frame);
    });
    connect(timeline, &PreviewTimeline::instructionActivated, this, [this](std::uint32_t behavior, std::uint32_t instruction) {
        select(FeatureKind::Behavior, int(behavior), int(instruction));
    });
    // What the runtime reports goes to the diagnostics; a breakpoint shows its instruction.
    connect(preview_, &PreviewPanel::reportsChanged, diagnostics_, [this] { diagnostics_->setReports(preview_->reports()); });
    connect(preview_, &PreviewPanel::breakpointHit, this,
            [this](int behavior, int instruction) { select(FeatureKind::Behavior, behavior, instruction); });
}

// A new document gets new lists, models and editors; the old ones go with the old document.
void MainWindow::setDocument(std::unique_ptr<Document> document)
{
    const int kindRow = kinds_->currentRow();
    while (lists_->count() > 1) {
        auto* widget = lists_->widget(1);
        lists_->removeWidget(widget);
        delete widget;
    }
    while (editors_->count() > 0) {
        auto* widget = editors_->widget(0);
        editors_->removeWidget(widget);
        delete widget;
    }
    // The old document lives until the new one has taken its place everywhere.
    const std::unique_ptr<Document> old = std::move(document_);
    document_ = std::move(document);
    auto* doc = document_.get();

    descriptionEditor_ = new DescriptionEditor(doc);
    editors_->addWidget(descriptionEditor_);
    for (const auto kind : allFeatureKinds) {
        const auto k = static_cast<std::size_t>(kind);
        auto* view = new QListView;
        view->setObjectName(QString("list_%1").arg(static_cast<int>(kind)));
        // The editor before the model: it then follows an insertion or removal (Document::changed)
        // before the list selects the new row and sets the editor to it.
        featureEditors_[k] = createFeatureEditor(kind, doc, nullptr);
        if (auto* behaviors = qobject_cast<BehaviorEditor*>(featureEditors_[k]))
            behaviors->setMonitor(preview_->monitor());  // the preview's live monitor (issue 15)
        models_[k] = new FeatureListModel(doc, kind, view);
        view->setModel(models_[k]);
        view->setDragDropMode(QAbstractItemView::InternalMove);
        view->setDefaultDropAction(Qt::MoveAction);
        view->setEditTriggers(QAbstractItemView::NoEditTriggers);
        // The list shortcuts (Delete, F2, Alt+Up...) act when the list has the focus.
        view->addActions({addFeature_, duplicateFeature_, renameFeature_, deleteFeature_, moveUp_, moveDown_});
        const int icon = view->style()->pixelMetric(QStyle::PM_SmallIconSize);
        view->setIconSize({icon, icon});
        listViews_[k] = view;
        lists_->addWidget(view);
        editors_->addWidget(featureEditors_[k]);
        connect(view->selectionModel(), &QItemSelectionModel::currentChanged, this,
                [this, kind](const QModelIndex& current) {
                    featureEditors_[static_cast<std::size_t>(kind)]->setIndex(current.isValid() ? current.row() : -1);
                    if (!showingDescription() && currentKind() == kind)
                        objectView_->setSelection(kind, current.isValid() ? current.row() : -1);
                    updateActions();
                });
        connect(view, &QListView::doubleClicked, this, [this] { renameCurrent(); });
        // A new feature is selected at once, so that its editor shows.
        connect(models_[k], &QAbstractItemModel::rowsInserted, view,
                [view](const QModelIndex&, int first) { view->setCurrentIndex(view->model()->index(first, 0)); });
        featureEditors_[k]->setIndex(-1);
    }
    // The undo and redo actions follow this document's stack.
    auto* stack = doc->undoStack();
    undoView_->setStack(stack);
    disconnect(undoAction_, nullptr, nullptr, nullptr);
    disconnect(redoAction_, nullptr, nullptr, nullptr);
    connect(undoAction_, &QAction::triggered, stack, &QUndoStack::undo);
    connect(redoAction_, &QAction::triggered, stack, &QUndoStack::redo);
    connect(stack, &QUndoStack::canUndoChanged, undoAction_, &QAction::setEnabled);
    connect(stack, &QUndoStack::canRedoChanged, redoAction_, &QAction::setEnabled);
    undoAction_->setEnabled(stack->canUndo());
    redoAction_->setEnabled(stack->canRedo());

    diagnostics_->setDocument(doc);
    objectView_->setDocument(doc);
    preview_->setDocument(doc);
    recovery_->watch(doc);
    connect(doc, &Document::modifiedChanged, this, [this] { updateTitle(); });
    connect(doc, &Document::fileNameChanged, this, [this] { updateTitle(); });
    updateTitle();
    showKind(kindRow < 0 ? rowOf(FeatureKind::Part) : kindRow);
}

void MainWindow::showKind(int row)
{
    if (row < 0)
        return;
    if (kinds_->currentRow() != row)
        kinds_->setCurrentRow(row);
    lists_->setCurrentIndex(row);
    editors_->setCurrentIndex(row);
    if (row != descriptionRow) {
        auto* view = listViews_[static_cast<std::size_t>(row - 1)];
        if (!view->currentIndex().isValid() && view->model()->rowCount() > 0)
            view->setCurrentIndex(view->model()->index(0, 0));
        view->setFocus();
        objectView_->setSelection(currentKind(), currentIndex());
    } else {
        objectView_->setSelection(FeatureKind::Part, -1);
    }
    updateActions();
}

bool MainWindow::showingDescription() const
{
    return kinds_->currentRow() == descriptionRow;
}

FeatureKind MainWindow::currentKind() const
{
    return static_cast<FeatureKind>(std::max(0, kinds_->currentRow() - 1));
}

int MainWindow::currentIndex() const
{
    if (showingDescription())
        return -1;
    const auto current = listViews_[static_cast<std::size_t>(currentKind())]->currentIndex();
    return current.isValid() ? current.row() : -1;
}

QListView* MainWindow::featureList(FeatureKind kind) const
{
    return listViews_[static_cast<std::size_t>(kind)];
}

QWidget* MainWindow::editor(FeatureKind kind) const
{
    return featureEditors_[static_cast<std::size_t>(kind)];
}

void MainWindow::select(FeatureKind kind, int index, int instruction)
{
    showKind(rowOf(kind));
    auto* view = featureList(kind);
    if (index >= 0)
        view->setCurrentIndex(view->model()->index(index, 0));
    if (instruction >= 0)
        featureEditors_[static_cast<std::size_t>(kind)]->selectInstruction(instruction);
}

void MainWindow::updateActions()
{
    const bool list = !showingDescription();
    const int index = currentIndex();
    const int count = list ? models_[static_cast<std::size_t>(currentKind())]->rowCount() : 0;
    addFeature_->setEnabled(list);
    duplicateFeature_->setEnabled(index >= 0);
    renameFeature_->setEnabled(index >= 0);
    deleteFeature_->setEnabled(index >= 0);
    moveUp_->setEnabled(index > 0);
    moveDown_->setEnabled(index >= 0 && index + 1 < count);
}

void MainWindow::addCurrent()
{
    if (showingDescription())
        return;
    addFeature(document(), currentKind(), currentIndex());
}

void MainWindow::duplicateCurrent()
{
    if (currentIndex() >= 0)
        duplicateFeature(document(), currentKind(), currentIndex());
}

void MainWindow::renameCurrent()
{
    const int index = currentIndex();
    if (index < 0)
        return;
    const auto kind = currentKind();
    const auto old = QString::fromStdString(featureName(document()->object(), kind, static_cast<std::size_t>(index)));
    bool ok = false;
    const auto name = QInputDialog::getText(this, tr("Rename %1").arg(kindName(kind).toLower()),
                                            tr("New name for %1 '%2':").arg(kindName(kind).toLower(), old),
                                            QLineEdit::Normal, old, &ok)
                          .trimmed();
    if (!ok || name == old)
        return;
    if (const auto problem = nameProblem(name.toStdString()); !problem.empty()) {
        QMessageBox::warning(this, tr("Rename"),
                             tr("'%1' cannot be a name: it %2.").arg(name, QString::fromUtf8(problem.data(),
                                                                                             static_cast<qsizetype>(problem.size()))));
        return;
    }
    renameFeature(document(), kind, index, name.toStdString());
}

void MainWindow::deleteCurrent()
{
    const int index = currentIndex();
    if (index < 0)
        return;
    const auto kind = currentKind();
    const auto& object = document()->object();
    const auto name = featureName(object, kind, static_cast<std::size_t>(index));
    // Another feature with the same name (a slot, a command line) keeps the references valid.
    bool shared = false;
    for (std::size_t i = 0; i < featureCount(object, kind); ++i)
        shared = shared || (static_cast<int>(i) != index && featureName(object, kind, i) == name);
    const auto used = shared ? std::vector<Usage>{} : usages(object, kind, name);
    if (!used.empty()) {
        QStringList places;
        for (const auto& usage : used)
            places << QString::fromStdString(usage.description);
        const auto answer = QMessageBox::question(
            this, tr("Delete %1").arg(kindName(kind).toLower()),
            tr("%1 '%2' is used in %n place(s):", nullptr, static_cast<int>(used.size()))
                    .arg(kindName(kind), QString::fromStdString(name)) +
                "\n\n" + places.mid(0, 12).join('\n') + (places.size() > 12 ? "\n..." : "") + "\n\n" +
                tr("Delete it anyway? Those places will name nothing."),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
        if (answer != QMessageBox::Yes)
            return;
    }
    removeFeature(document(), kind, index);
}

void MainWindow::moveCurrent(int delta)
{
    const int index = currentIndex();
    const int to = index + delta;
    if (index < 0 || to < 0 || to >= models_[static_cast<std::size_t>(currentKind())]->rowCount())
        return;
    moveFeature(document(), currentKind(), index, to);
    auto* view = featureList(currentKind());
    view->setCurrentIndex(view->model()->index(to, 0));
    updateActions();  // Up and Down depend on where the feature is now
}

void MainWindow::updateTitle()
{
    const auto& file = document()->fileName();
    setWindowFilePath(file.isEmpty() ? tr("untitled.so") : file);
    setWindowModified(document()->isModified());
    setWindowTitle(QString("%1[*] - somod").arg(file.isEmpty() ? tr("untitled") : QFileInfo(file).fileName()));
}

bool MainWindow::maybeSave()
{
    if (!document()->isModified())
        return true;
    const auto answer = QMessageBox::warning(this, tr("somod"), tr("The object has changes that are not saved."),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::newDocument()
{
    if (!maybeSave())
        return;
    recovery_->discard();
    setDocument(std::make_unique<Document>());
}

void MainWindow::open()
{
    if (!maybeSave())
        return;
    const auto path = QFileDialog::getOpenFileName(this, tr("Open smart object"), {}, fileFilter());
    if (!path.isEmpty())
        openFile(path);
}

bool MainWindow::openFile(const QString& path)
{
    std::vector<Diagnostic> diagnostics;
    auto opened = Document::open(path, diagnostics);
    if (!opened) {
        QStringList lines;
        for (const auto& d : diagnostics)
            lines << QString::fromStdString(d.toString());
        QMessageBox box(QMessageBox::Warning, tr("Open"), tr("%1 cannot be opened.").arg(QFileInfo(path).fileName()),
                        QMessageBox::Ok, this);
        box.setDetailedText(lines.join('\n'));
        box.setInformativeText(lines.isEmpty() ? QString() : lines.front());
        box.exec();
        return false;
    }
    recovery_->discard();
    setDocument(std::move(opened));
    addRecentFile(path);
    return true;
}

bool MainWindow::save()
{
    if (document()->fileName().isEmpty())
        return saveAs();
    return saveFile(document()->fileName());
}

bool MainWindow::saveAs()
{
    const auto path = QFileDialog::getSaveFileName(this, tr("Save smart object"), document()->fileName(), fileFilter());
    return !path.isEmpty() && saveFile(path);
}

bool MainWindow::saveFile(const QString& path)
{
    // The legacy format cannot hold everything: say what it would drop, first.
    const auto losses = document()->losses(path);
    if (!losses.empty()) {
        QStringList lines;
        for (const auto& d : losses)
            lines << QString::fromStdString(d.message);
        if (QMessageBox::warning(this, tr("Save"), tr("This format cannot hold everything:\n\n%1\n\nSave anyway?")
                                                       .arg(lines.join('\n')),
                                 QMessageBox::Save | QMessageBox::Cancel) != QMessageBox::Save)
            return false;
    }
    std::vector<Diagnostic> diagnostics;
    if (!document()->save(path, diagnostics)) {
        QStringList lines;
        for (const auto& d : diagnostics)
            if (d.severity == Severity::Error)
                lines << QString::fromStdString(d.message);
        QMessageBox::critical(this, tr("Save"), tr("The object was not saved:\n\n%1").arg(lines.join('\n')));
        return false;
    }
    recovery_->discard();
    addRecentFile(path);
    return true;
}

bool MainWindow::recoverUnsavedWork(bool ask)
{
    auto recovered = recovery_->recover(this, ask);
    if (!recovered)
        return false;
    setDocument(std::move(recovered));
    return true;
}

void MainWindow::addRecentFile(const QString& path)
{
    QSettings settings;
    auto files = settings.value("recentFiles").toStringList();
    const auto absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > maxRecentFiles)
        files.removeLast();
    settings.setValue("recentFiles", files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    recentMenu_->clear();
    const auto files = QSettings().value("recentFiles").toStringList();
    for (const auto& file : files) {
        auto* action = recentMenu_->addAction(QFileInfo(file).fileName());
        action->setToolTip(file);
        connect(action, &QAction::triggered, this, [this, file] {
            if (maybeSave())
                openFile(file);
        });
    }
    recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    recovery_->discard();
    QSettings settings;
    settings.setValue("mainWindow/geometry", saveGeometry());
    settings.setValue("mainWindow/state", saveState());
    event->accept();
}

}  // namespace somod::editor
