#pragma once

// The Qt3D classes the drawing library's headers name without needing their definitions.
namespace Qt3DCore {
class QBuffer;
class QEntity;
class QNode;
class QTransform;
}  // namespace Qt3DCore
namespace Qt3DRender {
class QEffect;
class QGeometryRenderer;
class QParameter;
}  // namespace Qt3DRender
