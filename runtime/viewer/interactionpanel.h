#pragma once

#include <QWidget>
#include <optional>
#include <string>
#include <vector>

class QComboBox;
class QListWidget;
class QPushButton;

namespace somod::runtime {
class Scene;
}

namespace somod::viewer {

// The object interaction window of thesis figure 6.8 (docs/soview.md): choose an object (here
// or by clicking it in the view), see the interactions it offers now (they change with its
// state), choose an actor or none (the object alone), Start. Add actor and Walk arm a click on
// the floor: a new actor stands there, or the chosen actor walks there.
class InteractionPanel final : public QWidget {
    Q_OBJECT
public:
    explicit InteractionPanel(QWidget* parent = nullptr);

    // The objects and actors of a scene just opened.
    void reset(const runtime::Scene& scene);
    // The interactions available now, and actors added since.
    void refresh(const runtime::Scene& scene);
    void selectObject(std::size_t instance);
    void selectActor(std::optional<std::size_t> user);
    std::optional<std::size_t> object() const;
    std::optional<std::size_t> actor() const;  // none: the object alone
    // Which floor click is armed (and disarms it).
    enum class FloorClick { None, PlaceActor, Walk };
    FloorClick armed() const;
    void disarm();

signals:
    void startRequested(std::size_t object, QString interaction, std::optional<std::size_t> actor);

private:
    void start();

    QComboBox* objects_ = nullptr;
    QListWidget* interactions_ = nullptr;
    QComboBox* actors_ = nullptr;
    QPushButton* start_ = nullptr;
    QPushButton* addActor_ = nullptr;
    QPushButton* walk_ = nullptr;
    std::vector<std::string> shown_;  // the interactions listed, to keep the selection when they stay
};

}  // namespace somod::viewer
