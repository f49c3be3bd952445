#include "gestureeditor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QVBoxLayout>

#include "editorwidgets.h"
#include "matrixeditor.h"
#include "somod/common/resourcefolder.h"

namespace somod::editor {
namespace {

enum Key : MergeKey { handShapeKey = 1, algorithmKey, partKey, parameterKey, matrixKey };

const Gesture& gestureAt(const Document* document, int index)
{
    return document->object().gestures[static_cast<std::size_t>(index)];
}

// The descriptions of action algorithms: the actions/ of the runtime's resource folder.
QString actionFolder()
{
    return QString::fromStdString((resourceFolder() / "actions").string());
}

}  // namespace

QStringList GestureEditor::handShapes()
{
    return {QStringLiteral("DrawerPull"), QStringLiteral("ButtonPress"), QStringLiteral("Grasp"),
            QStringLiteral("Flat"), QStringLiteral("Point")};
}

QStringList GestureEditor::actionAlgorithms()
{
    static const QStringList algorithms = [] {
        QStringList names = {QStringLiteral("ActionDefault"), QStringLiteral("PartialSpine"), QStringLiteral("Reach"),
                             QStringLiteral("Sit"), QStringLiteral("Keyframe")};
        for (const auto& file : QDir(actionFolder()).entryInfoList(QDir::Files, QDir::Name)) {
            const QString name = file.completeBaseName();
            if (!name.isEmpty() && !name.startsWith(QLatin1String("README"), Qt::CaseInsensitive) &&
                !names.contains(name))
                names << name;
        }
        return names;
    }();
    return algorithms;
}

GestureEditor::GestureEditor(Document* document, QWidget* parent)
    : FeatureEditor(document, FeatureKind::Gesture, parent), name_(createNameField(QStringLiteral("gestureName"))),
      handShape_(new NameChooser), modeledFor_(new QComboBox), algorithm_(new NameChooser),
      part_(new NameChooser(tr("(none)"))), follow_(new QCheckBox(tr("Follow"))), take_(new QCheckBox(tr("Take"))),
      put_(new QCheckBox(tr("Put"))), parameter_(new NumberSpinBox(-1e9, 1e9, 6, 0.01)), hand_(new MatrixEditor),
      diagnostics_(new DiagnosticsLabel)
{
    handShape_->setObjectName(QStringLiteral("gestureHandShape"));
    handShape_->setMarksUnknown(false);  // a file may name a hand shape of its own
    handShape_->setNames(handShapes());
    handShape_->setToolTip(tr("The shape the hand takes; files may name others"));
    modeledFor_->setObjectName(QStringLiteral("gestureModeledFor"));
    modeledFor_->addItem(tr("Left hand"), static_cast<int>(Hand::Left));
    modeledFor_->addItem(tr("Right hand"), static_cast<int>(Hand::Right));
    modeledFor_->setToolTip(tr("The hand the shape and the hand matrix were modelled for"));
    algorithm_->setObjectName(QStringLiteral("gestureAlgorithm"));
    algorithm_->setNames(actionAlgorithms());
    algorithm_->setToolTip(tr("How the actor performs the gesture"));
    part_->setObjectName(QStringLiteral("gesturePart"));
    part_->setToolTip(tr("The part the hand manipulates"));
    follow_->setObjectName(QStringLiteral("gestureFollow"));
    follow_->setToolTip(tr("The hand follows the part as a command moves it (opening, pressing)"));
    take_->setObjectName(QStringLiteral("gestureTake"));
    take_->setToolTip(tr("The actor takes the part once the hand reaches it"));
    put_->setObjectName(QStringLiteral("gesturePut"));
    put_->setToolTip(tr("The actor puts the part it holds here"));
    parameter_->setObjectName(QStringLiteral("gestureParameter"));
    parameter_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
    parameter_->setToolTip(tr("A number for the action algorithm; what it means depends on the algorithm"));
    hand_->setObjectName(QStringLiteral("gestureHandMatrix"));
    diagnostics_->setObjectName(QStringLiteral("gestureDiagnostics"));

    auto* handRow = new QHBoxLayout;
    handRow->addWidget(handShape_, 1);
    handRow->addWidget(modeledFor_);
    auto* flags = new QHBoxLayout;
    for (auto* box : {follow_, take_, put_})
        flags->addWidget(box);
    flags->addStretch();
    auto* form = new QFormLayout;
    setUpForm(form);
    form->addRow(tr("Name:"), name_);
    form->addRow(tr("Hand shape:"), handRow);
    form->addRow(tr("Action algorithm:"), algorithm_);
    form->addRow(tr("Parameter:"), parameter_);
    form->addRow(tr("Part:"), part_);
    form->addRow(QString(), flags);
    auto* handBox = new QGroupBox(tr("Hand, relative to the object"));
    auto* handLayout = new QVBoxLayout(handBox);
    handLayout->addWidget(hand_);
    auto* layout = layOutEditor(this, diagnostics_);
    layout->addLayout(form);
    layout->addWidget(handBox);
    layout->addStretch();

    connect(handShape_, &NameChooser::nameEdited, this, [this](const QString& name) {
        edit(tr("Change the hand shape of %1"), handShapeKey, [&](Gesture& g) { g.handShape = name.toStdString(); });
    });
    connect(modeledFor_, &QComboBox::currentIndexChanged, this, [this] {
        const auto hand = static_cast<Hand>(modeledFor_->currentData().toInt());
        edit(tr("Change the hand %1 was modelled for"), 0, [&](Gesture& g) { g.modeledFor = hand; });
    });
    connect(algorithm_, &NameChooser::nameEdited, this, [this](const QString& name) {
        edit(tr("Change the action algorithm of %1"), algorithmKey,
             [&](Gesture& g) { g.algorithm = name.toStdString(); });
    });
    connect(part_, &NameChooser::nameEdited, this, [this](const QString& name) {
        edit(tr("Change the part of %1"), partKey, [&](Gesture& g) { g.part = name.toStdString(); });
    });
    connect(follow_, &QCheckBox::toggled, this, [this](bool on) {
        edit(on ? tr("Make %1 follow its part") : tr("Make %1 not follow its part"), 0,
             [&](Gesture& g) { g.follow = on; });
    });
    connect(take_, &QCheckBox::toggled, this, [this](bool on) {
        edit(on ? tr("Make %1 take its part") : tr("Make %1 not take its part"), 0, [&](Gesture& g) { g.take = on; });
    });
    connect(put_, &QCheckBox::toggled, this, [this](bool on) {
        edit(on ? tr("Make %1 put its part") : tr("Make %1 not put its part"), 0, [&](Gesture& g) { g.put = on; });
    });
    connect(parameter_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        edit(tr("Change the parameter of %1"), parameterKey, [&](Gesture& g) { g.parameter = value; });
    });
    connect(hand_, &MatrixEditor::edited, this, [this](const Matrix4& matrix, int field) {
        edit(tr("Place the hand of %1"), matrixKey + field, [&](Gesture& g) { g.handMatrix = matrix; });
    });
}

template <typename Change>
void GestureEditor::edit(const QString& text, MergeKey key, Change&& change)
{
    if (refreshing() || index() < 0)
        return;
    editFeature<FeatureKind::Gesture>(document(), index(), text.arg(toQString(gestureAt(document(), index()).name)),
                                      key, std::forward<Change>(change));
}

void GestureEditor::refresh()
{
    if (index() < 0) {
        name_->clear();
        diagnostics_->showDiagnostics({});
        return;
    }
    const Gesture& gesture = gestureAt(document(), index());
    setTextIfChanged(name_, toQString(gesture.name));
    handShape_->setName(toQString(gesture.handShape));
    setCurrentIndexIfChanged(modeledFor_, modeledFor_->findData(static_cast<int>(gesture.modeledFor)));
    algorithm_->setName(toQString(gesture.algorithm));
    part_->setNames(featureNames(document()->object(), FeatureKind::Part));
    part_->setName(toQString(gesture.part));
    setCheckedIfChanged(follow_, gesture.follow);
    setCheckedIfChanged(take_, gesture.take);
    setCheckedIfChanged(put_, gesture.put);
    parameter_->display(gesture.parameter);
    hand_->setMatrix(gesture.handMatrix);
    diagnostics_->showDiagnostics(document()->diagnosticsAbout(kind(), index()));
}

}  // namespace somod::editor
