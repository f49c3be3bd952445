#include "handclues.h"

#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>

#include "qt3dmeshes.h"
#include "shapes.h"

namespace somod::view {
namespace {

constexpr int shapeCount = 3 * 2;  // HandShape by hand

int shapeKey(const std::string& name, bool right)
{
    return int(handShapeOf(name)) * 2 + int(right);
}

}  // namespace

HandClueDrawing::HandClueDrawing(Qt3DCore::QEntity* root, Qt3DRender::QEffect* effect,
                                 Qt3DCore::QBuffer* identityPlacement)
    : root_(new Qt3DCore::QEntity(root)), effect_(effect), identityPlacement_(identityPlacement),
      meshes_(shapeCount)
{
    hand_ = makePiece(shapeKey("flat", true), handColor());
    hand_.entity->setEnabled(false);
}

HandClueDrawing::~HandClueDrawing()
{
    delete root_;
}

SharedMesh HandClueDrawing::meshOf(int shape)
{
    auto& mesh = meshes_[std::size_t(shape)];
    if (!mesh) {
        auto built = handMesh(HandShape(shape / 2), shape % 2 == 1, clueColor());
        built.computeBounds();
        mesh = std::make_shared<const RenderMesh>(std::move(built));
    }
    return mesh;
}

HandClueDrawing::Piece HandClueDrawing::makePiece(int shape, const QColor& color)
{
    const auto made = makeShadedEntity(*meshOf(shape), effect_, identityPlacement_, color, root_);
    Piece piece;
    piece.shape = shape;
    piece.entity = made.entity;
    piece.transform = made.transform;
    piece.color = made.color;
    return piece;
}

void HandClueDrawing::showClues(const std::vector<Clue>& clues)
{
    clues_ = clues;
    for (std::size_t i = 0; i < clues.size(); ++i) {
        const int shape = shapeKey(clues[i].shape, clues[i].right);
        const QColor color = clues[i].current ? currentClueColor() : clueColor();
        if (i == pieces_.size())
            pieces_.push_back(makePiece(shape, color));
        auto& piece = pieces_[i];
        if (piece.shape != shape) {
            delete piece.entity;
            piece = makePiece(shape, color);
        }
        piece.color.set(color);
        piece.transform->setMatrix(clues[i].frame);
        piece.entity->setEnabled(true);
    }
    for (std::size_t i = clues.size(); i < pieces_.size(); ++i)
        pieces_[i].entity->setEnabled(false);
    shown_ = clues.size();
}

void HandClueDrawing::showHand(bool shown, const QMatrix4x4& frame)
{
    hand_.entity->setEnabled(shown);
    if (shown)
        hand_.transform->setMatrix(frame);
}

}  // namespace somod::view
