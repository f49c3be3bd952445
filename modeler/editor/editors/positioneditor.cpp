#include "positioneditor.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <cmath>
#include <numbers>

#include "editorwidgets.h"

namespace somod::editor {
namespace {

enum Key : MergeKey { pointKey = 1, directionKey = pointKey + 3 };

const Position& positionAt(const Document* document, int index)
{
    return document->object().positions[static_cast<std::size_t>(index)];
}

double length(const Vec3& v)
{
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

}  // namespace

PositionEditor::PositionEditor(Document* document, QWidget* parent)
    : FeatureEditor(document, FeatureKind::Position, parent), name_(createNameField(QStringLiteral("positionName"))),
      heading_(new QLabel), normalize_(new QPushButton(tr("Normalise"))), slots_(new QLabel),
      diagnostics_(new DiagnosticsLabel)
{
    createTriple(point_, QStringLiteral("position"), 1e8, 6, 10);
    createTriple(direction_, QStringLiteral("positionDirection"), 1e6, 6, 0.1);
    heading_->setObjectName(QStringLiteral("positionHeading"));
    normalize_->setObjectName(QStringLiteral("positionNormalize"));
    normalize_->setToolTip(tr("Makes the direction one unit long"));
    slots_->setObjectName(QStringLiteral("positionSlots"));
    slots_->setWordWrap(true);
    diagnostics_->setObjectName(QStringLiteral("positionDiagnostics"));

    auto* headingRow = new QHBoxLayout;
    headingRow->addWidget(heading_, 1);
    headingRow->addWidget(normalize_);
    auto* form = new QFormLayout;
    setUpForm(form);
    form->addRow(tr("Name:"), name_);
    form->addRow(tr("Point (mm):"), tripleRow(point_[0], point_[1], point_[2]));
    form->addRow(tr("Direction:"), tripleRow(direction_[0], direction_[1], direction_[2]));
    form->addRow(QString(), headingRow);
    form->addRow(tr("Slots:"), slots_);
    auto* layout = layOutEditor(this, diagnostics_);
    layout->addLayout(form);
    layout->addStretch();

    for (int i = 0; i < 3; ++i) {
        connect(point_[i], &QDoubleSpinBox::valueChanged, this, [this, i](double value) {
            edit(tr("Move %1"), pointKey + i, [&](Position& p) { p.point[static_cast<std::size_t>(i)] = value; });
        });
        connect(direction_[i], &QDoubleSpinBox::valueChanged, this, [this, i](double value) {
            edit(tr("Turn %1"), directionKey + i,
                 [&](Position& p) { p.direction[static_cast<std::size_t>(i)] = value; });
        });
    }
    connect(normalize_, &QPushButton::clicked, this, [this] {
        edit(tr("Normalise the direction of %1"), 0, [](Position& p) {
            const double n = length(p.direction);
            if (n > 0)
                for (auto& c : p.direction)
                    c /= n;
        });
    });
}

template <typename Change>
void PositionEditor::edit(const QString& text, MergeKey key, Change&& change)
{
    if (refreshing() || index() < 0)
        return;
    editFeature<FeatureKind::Position>(document(), index(),
                                       text.arg(toQString(positionAt(document(), index()).name)), key,
                                       std::forward<Change>(change));
}

void PositionEditor::refresh()
{
    if (index() < 0) {
        name_->clear();
        heading_->clear();
        slots_->clear();
        diagnostics_->showDiagnostics({});
        return;
    }
    const Position& position = positionAt(document(), index());
    setTextIfChanged(name_, toQString(position.name));
    for (std::size_t i = 0; i < 3; ++i) {
        point_[i]->display(position.point[i]);
        direction_[i]->display(position.direction[i]);
    }
    // The heading is what the runtime turns a user to: the yaw about +y, 0 facing +z.
    const auto& d = position.direction;
    const double n = length(d);
    if (std::hypot(d[0], d[2]) < 1e-9)
        heading_->setText(n == 0 ? tr("No direction: the user keeps the way it faces.")
                                 : tr("Straight up or down: the user keeps the way it faces."));
    else
        heading_->setText(tr("Facing %1\u00b0 about the vertical (0\u00b0 is +z, 90\u00b0 is +x)")
                              .arg(QLocale().toString(std::atan2(d[0], d[2]) * 180 / std::numbers::pi, 'f', 1)));
    normalize_->setEnabled(n > 0 && std::fabs(n - 1) > 1e-9);

    int slot = 0;
    int count = 0;
    for (std::size_t i = 0; i < document()->object().positions.size(); ++i)
        if (document()->object().positions[i].name == position.name) {
            ++count;
            if (static_cast<int>(i) == index())
                slot = count;
        }
    slots_->setText(count == 1 ? tr("the only position with this name")
                               : tr("slot %1 of %2 positions with this name: users are sent to the one with "
                                    "the fewest users")
                                     .arg(slot)
                                     .arg(count));
    diagnostics_->showDiagnostics(document()->diagnosticsAbout(kind(), index()));
}

}  // namespace somod::editor
