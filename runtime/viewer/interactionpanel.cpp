#include "interactionpanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGroupBox>
#include <QSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "somod/runtime/directinteraction.h"
#include "somod/runtime/scenario.h"

namespace somod::viewer {

InteractionPanel::InteractionPanel(QWidget* parent) : QWidget(parent)
{
    setObjectName("interactionPanel");
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    objects_ = new QComboBox(this);
    objects_->setObjectName("objects");
    actors_ = new QComboBox(this);
    actors_->setObjectName("actors");
    form->addRow("Object", objects_);
    form->addRow("Actor", actors_);
    layout->addLayout(form);
    layout->addWidget(new QLabel("Available interactions", this));
    interactions_ = new QListWidget(this);
    interactions_->setObjectName("interactions");
    layout->addWidget(interactions_, 1);
    start_ = new QPushButton("Start", this);
    start_->setObjectName("start");
    layout->addWidget(start_);
    auto* floor = new QHBoxLayout;
    addActor_ = new QPushButton("Add actor", this);
    addActor_->setObjectName("addActor");
    addActor_->setCheckable(true);
    addActor_->setToolTip("Then click the floor where the new actor stands");
    walk_ = new QPushButton("Walk", this);
    walk_->setObjectName("walk");
    walk_->setCheckable(true);
    walk_->setToolTip("Then click the floor where the chosen actor walks to");
    floor->addWidget(addActor_);
    floor->addWidget(walk_);
    layout->addLayout(floor);

    auto* direct = new QGroupBox("Direct interaction", this);
    auto* directForm = new QFormLayout(direct);
    directHand_ = new QCheckBox("Virtual hand (H)", direct);
    directHand_->setObjectName("directHand");
    directHand_->setToolTip("The mouse moves the hand in the plane facing you, the wheel pushes it, Q/E and R/F turn it");
    visibility_ = new QSpinBox(direct);
    visibility_->setObjectName("visibility");
    visibility_->setRange(50, 10000);
    visibility_->setSingleStep(50);
    visibility_->setSuffix(" mm");
    visibility_->setValue(int(runtime::DirectInteractionOptions{}.visibilityMm));
    activation_ = new QSpinBox(direct);
    activation_->setObjectName("activation");
    activation_->setRange(5, 1000);
    activation_->setSingleStep(5);
    activation_->setSuffix(" mm");
    activation_->setValue(int(runtime::DirectInteractionOptions{}.activationMm));
    directForm->addRow(directHand_);
    directForm->addRow("Clues within", visibility_);
    directForm->addRow("Triggers within", activation_);
    layout->addWidget(direct);
    connect(directHand_, &QCheckBox::toggled, this, &InteractionPanel::directHandToggled);
    connect(visibility_, &QSpinBox::valueChanged, this, &InteractionPanel::distancesChanged);
    connect(activation_, &QSpinBox::valueChanged, this, &InteractionPanel::distancesChanged);

    connect(start_, &QPushButton::clicked, this, &InteractionPanel::start);
    connect(interactions_, &QListWidget::itemDoubleClicked, this, &InteractionPanel::start);
    connect(objects_, &QComboBox::currentIndexChanged, this, [this] {
        shown_.clear();
        emit objectChosen();
    });
    connect(addActor_, &QPushButton::toggled, this, [this](bool on) {
        if (on)
            walk_->setChecked(false);
    });
    connect(walk_, &QPushButton::toggled, this, [this](bool on) {
        if (on)
            addActor_->setChecked(false);
    });
}

void InteractionPanel::reset(const runtime::ScenarioPlayer& player)
{
    const auto& scene = player.scene();
    objects_->clear();
    for (std::uint32_t i = 0; i < scene.instanceCount(); ++i)
        objects_->addItem(QString::fromStdString(scene.instance(i).name()));
    actors_->clear();
    actors_->addItem("(none: the object alone)");
    shown_.clear();
    disarm();
    refresh(player);
    if (actors_->count() > 1)
        actors_->setCurrentIndex(1);
}

void InteractionPanel::refresh(const runtime::ScenarioPlayer& player)
{
    const auto& scene = player.scene();
    const auto& actors = player.scenario().actors;
    while (actors_->count() - 1 < int(actors.size()))
        actors_->addItem(QString::fromStdString(actors[std::size_t(actors_->count() - 1)].name));
    const auto instance = object();
    std::vector<std::string> now;
    if (instance)
        for (const auto name : scene.interactions(std::uint32_t(*instance)))
            now.emplace_back(name);
    if (now == shown_)
        return;
    const QString chosen = interactions_->currentItem() ? interactions_->currentItem()->text() : QString();
    interactions_->clear();
    for (const auto& name : now) {
        auto* item = new QListWidgetItem(QString::fromStdString(name), interactions_);
        if (item->text() == chosen)
            interactions_->setCurrentItem(item);
    }
    if (!interactions_->currentItem() && interactions_->count() > 0)
        interactions_->setCurrentRow(0);
    shown_ = std::move(now);
}

void InteractionPanel::selectObject(std::size_t instance)
{
    objects_->setCurrentIndex(int(instance));
}

void InteractionPanel::selectActor(std::optional<std::size_t> user)
{
    actors_->setCurrentIndex(user ? int(*user) + 1 : 0);
}

std::optional<std::size_t> InteractionPanel::object() const
{
    return objects_->currentIndex() >= 0 ? std::optional<std::size_t>(std::size_t(objects_->currentIndex())) : std::nullopt;
}

std::optional<std::size_t> InteractionPanel::actor() const
{
    return actors_->currentIndex() > 0 ? std::optional<std::size_t>(std::size_t(actors_->currentIndex() - 1))
                                       : std::nullopt;
}

InteractionPanel::FloorClick InteractionPanel::armed() const
{
    return addActor_->isChecked() ? FloorClick::PlaceActor : walk_->isChecked() ? FloorClick::Walk : FloorClick::None;
}

void InteractionPanel::disarm()
{
    addActor_->setChecked(false);
    walk_->setChecked(false);
}

bool InteractionPanel::directHand() const
{
    return directHand_->isChecked();
}

void InteractionPanel::setDirectHand(bool on)
{
    directHand_->setChecked(on);
}

double InteractionPanel::visibility() const
{
    return visibility_->value();
}

double InteractionPanel::activation() const
{
    return activation_->value();
}

void InteractionPanel::start()
{
    const auto instance = object();
    if (!instance || !interactions_->currentItem())
        return;
    emit startRequested(*instance, interactions_->currentItem()->text(), actor());
}

}  // namespace somod::viewer
