#pragma once

#include <QWidget>
#include <array>

#include "somod/common/matrix.h"

class QComboBox;
class QFormLayout;
class QLabel;
class QTableWidget;
class QToolButton;

namespace somod::editor {

class NumberSpinBox;

// Edits a placement matrix as a position, a rotation (Euler angles or axis and angle) and a
// scale, or as the raw row-vector matrix; it emits edited() only for a value the user changed.
class MatrixEditor final : public QWidget {
    Q_OBJECT
public:
    // What an edit changed, so that successive edits of one field merge into one undo step.
    enum Field {
        PositionX, PositionY, PositionZ,
        EulerX, EulerY, EulerZ,
        AxisX, AxisY, AxisZ, Angle,
        ScaleX, ScaleY, ScaleZ,
        Raw,  // + row * 4 + column
    };
    static constexpr int fieldCount = Raw + 16;
    enum class RotationMode { Euler, AxisAngle };

    explicit MatrixEditor(QWidget* parent = nullptr);

    const Matrix4& matrix() const { return matrix_; }
    // Shows `matrix`; emits nothing. Showing the matrix it has just emitted keeps the values
    // as typed (an axis not normalised, an angle past 180 degrees).
    void setMatrix(const Matrix4& matrix);
    void setRotationMode(RotationMode mode);
    RotationMode rotationMode() const;
    void setRawMatrixVisible(bool visible);

signals:
    void edited(const somod::Matrix4& matrix, int field);

private:
    void decompose();
    void updateFields();
    void editPosition(int axis, double value);
    void editRotation(Field field, double value);
    void editScale(int axis, double value);
    void editRaw(int row, int column);
    void composeLinear();
    void emitEdit(const Matrix4& matrix, int field);

    Matrix4 matrix_;
    bool shown_ = false;
    bool updating_ = false;
    // The decomposition shown, at full precision.
    std::array<double, 9> rotation_{1, 0, 0, 0, 1, 0, 0, 0, 1};  // column-vector, row-major
    std::array<double, 3> euler_{};                               // degrees
    std::array<double, 3> axis_{0, 1, 0};
    double angle_ = 0;  // degrees
    std::array<double, 3> scale_{1, 1, 1};
    bool degenerate_ = false;
    double offBy_ = 0;       // how far the matrix is from a rotation and a scale
    bool scaleShown_ = false;

    QFormLayout* form_;
    NumberSpinBox* position_[3];
    QComboBox* mode_;
    NumberSpinBox* eulerFields_[3];
    NumberSpinBox* axisFields_[3];
    NumberSpinBox* angleField_;
    NumberSpinBox* scaleFields_[3];
    QWidget* eulerRow_;
    QWidget* axisRow_;
    QWidget* angleRow_;
    QWidget* scaleRow_;
    QLabel* note_;
    QToolButton* rawToggle_;
    QWidget* rawPanel_;
    QTableWidget* raw_;
};

}  // namespace somod::editor
