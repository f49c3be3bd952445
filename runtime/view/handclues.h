#pragma once

#include <QColor>
#include <QMatrix4x4>
#include <vector>

#include "qt3dforward.h"
#include "rendermesh.h"
#include "shading.h"

namespace somod::view {

// The hands of direct interaction (thesis chapter 7, docs/soview.md): the person's virtual hand
// and the hand clues the runtime's DirectInteraction shows, each drawn as its gesture's hand
// shape at the gesture's frame (green; orange for the gesture of the behavior under way).
class HandClueDrawing {
public:
    struct Clue {
        QMatrix4x4 frame;  // world: the gesture's hand frame
        std::string shape; // the gesture's hand-shape name (shapes.h: handShapeOf)
        bool right = true;
        bool current = false;
    };

    HandClueDrawing(Qt3DCore::QEntity* root, Qt3DRender::QEffect* effect, Qt3DCore::QBuffer* identityPlacement);
    ~HandClueDrawing();
    HandClueDrawing(const HandClueDrawing&) = delete;
    HandClueDrawing& operator=(const HandClueDrawing&) = delete;

    // The clues to show now; the others are hidden.
    void showClues(const std::vector<Clue>& clues);
    // The virtual hand at `frame`, or hidden.
    void showHand(bool shown, const QMatrix4x4& frame = {});
    std::size_t shownClues() const { return shown_; }
    const std::vector<Clue>& clues() const { return clues_; }

    static QColor clueColor() { return {90, 200, 110}; }
    static QColor currentClueColor() { return {255, 150, 40}; }
    static QColor handColor() { return {235, 190, 160}; }

private:
    struct Piece {
        Qt3DCore::QEntity* entity = nullptr;
        Qt3DCore::QTransform* transform = nullptr;
        ShadedColor color;
        int shape = -1;  // which mesh it shows (handShapeOf * 2 + right)
    };
    Piece makePiece(int shape, const QColor& color);
    SharedMesh meshOf(int shape);

    Qt3DCore::QEntity* root_;
    Qt3DRender::QEffect* effect_;
    Qt3DCore::QBuffer* identityPlacement_;
    std::vector<SharedMesh> meshes_;  // by shape
    std::vector<Piece> pieces_;
    std::vector<Clue> clues_;
    std::size_t shown_ = 0;
    Piece hand_;
};

}  // namespace somod::view
