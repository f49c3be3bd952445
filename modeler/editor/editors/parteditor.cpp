#include "parteditor.h"

#include <QCheckBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "editorwidgets.h"
#include "matrixeditor.h"

namespace somod::editor {
namespace {

enum Key : MergeKey { fileKey = 1, parentKey, massKey, centerKey, matrixKey = centerKey + 3 };

const Part& partAt(const Document* document, int index)
{
    return document->object().parts[static_cast<std::size_t>(index)];
}

}  // namespace

PartEditor::PartEditor(Document* document, QWidget* parent)
    : FeatureEditor(document, FeatureKind::Part, parent), name_(createNameField(QStringLiteral("partName"))),
      file_(new QLineEdit), browse_(new QPushButton(tr("Browse..."))), parent_(new NameChooser(tr("(root)"))),
      hasMass_(new QCheckBox(tr("Mass:"))), mass_(new NumberSpinBox(-1e9, 1e9, 6, 0.1)),
      hasCenter_(new QCheckBox(tr("Centre of mass (mm):"))), matrix_(new MatrixEditor),
      diagnostics_(new DiagnosticsLabel)
{
    file_->setObjectName(QStringLiteral("partFile"));
    file_->setToolTip(tr("The geometry, relative to the object's folder"));
    browse_->setObjectName(QStringLiteral("partBrowse"));
    parent_->setObjectName(QStringLiteral("partParent"));
    parent_->setToolTip(tr("The part whose movements this one follows; both placements are in the object's coordinates"));
    hasMass_->setObjectName(QStringLiteral("partHasMass"));
    mass_->setObjectName(QStringLiteral("partMass"));
    mass_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
    hasCenter_->setObjectName(QStringLiteral("partHasCenterOfMass"));
    hasCenter_->setToolTip(tr("A centre of mass needs a mass"));
    createTriple(center_, QStringLiteral("partCenterOfMass"), 1e8, 6, 10);
    matrix_->setObjectName(QStringLiteral("partMatrix"));
    diagnostics_->setObjectName(QStringLiteral("partDiagnostics"));

    auto* fileRow = new QHBoxLayout;
    fileRow->addWidget(file_, 1);
    fileRow->addWidget(browse_);
    auto* form = new QFormLayout;
    setUpForm(form);
    form->addRow(tr("Name:"), name_);
    form->addRow(tr("Geometry file:"), fileRow);
    form->addRow(tr("Parent:"), parent_);
    form->addRow(hasMass_, mass_);
    form->addRow(hasCenter_, tripleRow(center_[0], center_[1], center_[2]));
    auto* placement = new QGroupBox(tr("Placement in the object"));
    auto* placementLayout = new QVBoxLayout(placement);
    placementLayout->addWidget(matrix_);
    auto* layout = layOutEditor(this, diagnostics_);
    layout->addLayout(form);
    layout->addWidget(placement);
    layout->addStretch();

    connect(file_, &QLineEdit::textEdited, this, [this](const QString& text) {
        edit(tr("Change the geometry file of %1"), fileKey, [&](Part& p) { p.file = text.toStdString(); });
    });
    connect(browse_, &QPushButton::clicked, this, &PartEditor::browse);
    connect(parent_, &NameChooser::nameEdited, this, [this](const QString& name) {
        edit(tr("Change the parent of %1"), parentKey, [&](Part& p) { p.parent = name.toStdString(); });
    });
    connect(hasMass_, &QCheckBox::toggled, this, [this](bool on) {
        edit(on ? tr("Give %1 a mass") : tr("Remove the mass of %1"), 0, [&](Part& p) {
            p.mass = on ? std::optional<double>(mass_->value()) : std::nullopt;
            if (!on)
                p.centerOfMass.reset();  // the formats keep no centre of mass without a mass
        });
    });
    connect(mass_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        edit(tr("Change the mass of %1"), massKey, [&](Part& p) {
            if (p.mass)
                p.mass = value;
        });
    });
    connect(hasCenter_, &QCheckBox::toggled, this, [this](bool on) {
        edit(on ? tr("Give %1 a centre of mass") : tr("Remove the centre of mass of %1"), 0, [&](Part& p) {
            if (on && p.mass)
                p.centerOfMass = Vec3{center_[0]->value(), center_[1]->value(), center_[2]->value()};
            else
                p.centerOfMass.reset();
        });
    });
    for (int i = 0; i < 3; ++i)
        connect(center_[i], &QDoubleSpinBox::valueChanged, this, [this, i](double value) {
            edit(tr("Move the centre of mass of %1"), centerKey + i, [&](Part& p) {
                if (p.centerOfMass)
                    (*p.centerOfMass)[static_cast<std::size_t>(i)] = value;
            });
        });
    connect(matrix_, &MatrixEditor::edited, this, [this](const Matrix4& matrix, int field) {
        edit(tr("Place %1"), matrixKey + field, [&](Part& p) { p.matrix = matrix; });
    });
}

template <typename Change>
void PartEditor::edit(const QString& text, MergeKey key, Change&& change)
{
    if (refreshing() || index() < 0)
        return;
    editFeature<FeatureKind::Part>(document(), index(), text.arg(toQString(partAt(document(), index()).name)), key,
                                   std::forward<Change>(change));
}

void PartEditor::refresh()
{
    if (index() < 0) {
        name_->clear();
        file_->clear();
        diagnostics_->showDiagnostics({});
        return;
    }
    const Part& part = partAt(document(), index());
    setTextIfChanged(name_, toQString(part.name));
    setTextIfChanged(file_, toQString(part.file));
    QStringList others = featureNames(document()->object(), FeatureKind::Part);
    others.removeAll(toQString(part.name));
    parent_->setNames(others);
    parent_->setName(toQString(part.parent));
    setCheckedIfChanged(hasMass_, part.mass.has_value());
    mass_->setEnabled(part.mass.has_value());
    if (part.mass)
        mass_->display(*part.mass);
    hasCenter_->setEnabled(part.mass.has_value() || part.centerOfMass.has_value());
    setCheckedIfChanged(hasCenter_, part.centerOfMass.has_value());
    for (std::size_t i = 0; i < 3; ++i) {
        center_[i]->setEnabled(part.centerOfMass.has_value());
        if (part.centerOfMass)
            center_[i]->display((*part.centerOfMass)[i]);
    }
    matrix_->setMatrix(part.matrix);
    diagnostics_->showDiagnostics(document()->diagnosticsAbout(kind(), index()));
}

// Part files are relative to the object's folder; an object not saved yet has none, and the
// path stays absolute (the diagnostics say so) until the user types a relative one.
void PartEditor::browse()
{
    if (index() < 0)
        return;
    const Part& part = partAt(document(), index());
    const QString documentFile = document()->fileName();
    const QString folder = documentFile.isEmpty() ? QString() : QFileInfo(documentFile).absolutePath();
    const QString current =
        folder.isEmpty() || part.file.empty() ? folder : QDir(folder).filePath(toQString(part.file));
    const QString chosen = QFileDialog::getOpenFileName(
        this, tr("Geometry of %1").arg(toQString(part.name)), current,
        tr("Geometry (*.iv *.wrl *.obj *.gltf *.glb *.stl *.ply *.off *.3ds *.dae *.fbx);;All files (*)"));
    if (chosen.isEmpty())
        return;
    const QString file = folder.isEmpty() ? chosen : QDir(folder).relativeFilePath(chosen);
    edit(tr("Choose the geometry file of %1"), 0, [&](Part& p) { p.file = file.toStdString(); });
}

}  // namespace somod::editor
