#pragma once

#include <QWidget>
#include <optional>
#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QSpinBox;
class QListWidget;
class QPushButton;

namespace somod::runtime {
class ScenarioPlayer;
}

namespace somod::viewer {

// The object interaction window of thesis figure 6.8 (docs/soview.md): choose an object (here
// or by clicking it in the view), see the interactions it offers now (they change with its
// state), choose an actor or none (the object alone), Start. Add actor and Walk arm a click on
// the floor: a new actor stands there, or the chosen actor walks there. Direct hand turns on the
// person's virtual hand (thesis chapter 7) with its visibility and activation distances.
class InteractionPanel final : public QWidget {
    Q_OBJECT
public:
    explicit InteractionPanel(QWidget* parent = nullptr);

    // The objects and actors of a scenario just opened (actors are the scenario's, numbered as
    // ScenarioPlayer::addRequest numbers them; the virtual hand's user is not one).
    void reset(const runtime::ScenarioPlayer& player);
    // The interactions available now, and actors added since.
    void refresh(const runtime::ScenarioPlayer& player);
    void selectObject(std::size_t instance);
    void selectActor(std::optional<std::size_t> user);
    std::optional<std::size_t> object() const;
    std::optional<std::size_t> actor() const;  // none: the object alone
    // Which floor click is armed (and disarms it).
    enum class FloorClick { None, PlaceActor, Walk };
    FloorClick armed() const;
    void disarm();

    // Direct interaction: whether the virtual hand is on, and its two distances (mm).
    bool directHand() const;
    void setDirectHand(bool on);
    double visibility() const;
    double activation() const;

signals:
    void startRequested(std::size_t object, QString interaction, std::optional<std::size_t> actor);
    void directHandToggled(bool on);
    void objectChosen();
    void distancesChanged();

private:
    void start();

    QComboBox* objects_ = nullptr;
    QListWidget* interactions_ = nullptr;
    QComboBox* actors_ = nullptr;
    QPushButton* start_ = nullptr;
    QPushButton* addActor_ = nullptr;
    QPushButton* walk_ = nullptr;
    QCheckBox* directHand_ = nullptr;
    QSpinBox* visibility_ = nullptr;
    QSpinBox* activation_ = nullptr;
    std::vector<std::string> shown_;  // the interactions listed, to keep the selection when they stay
};

}  // namespace somod::viewer
