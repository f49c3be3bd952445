#include "matrixeditor.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <QComboBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "editorwidgets.h"

namespace somod::editor {
namespace {

constexpr double degrees = 180.0 / std::numbers::pi;
// Below this, a scale reads as 1: the desk's two-decimal hand matrices are 0.3 % off.
constexpr double visibleScale = 0.005;
// Above this, the matrix is not a rotation and a scale, and the editor says so.
constexpr double visibleError = 1e-4;

using Matrix3 = Eigen::Matrix3d;

Matrix3 toEigen(const std::array<double, 9>& m)
{
    Matrix3 r;
    for (Eigen::Index i = 0; i < 3; ++i)
        for (Eigen::Index j = 0; j < 3; ++j)
            r(i, j) = m[static_cast<std::size_t>(i * 3 + j)];
    return r;
}

std::array<double, 9> fromEigen(const Matrix3& m)
{
    std::array<double, 9> r{};
    for (Eigen::Index i = 0; i < 3; ++i)
        for (Eigen::Index j = 0; j < 3; ++j)
            r[static_cast<std::size_t>(i * 3 + j)] = m(i, j);
    return r;
}

// Euler angles in degrees for R = Rz * Ry * Rx (column vectors): the point turns about x,
// then y, then z, all fixed axes. x and z are in (-180, 180], y in [-90, 90].
std::array<double, 3> eulerOf(const Matrix3& r)
{
    const double sinY = std::clamp(-r(2, 0), -1.0, 1.0);
    const double y = std::asin(sinY);
    double x = 0;
    double z = 0;
    if (std::abs(sinY) < 1 - 1e-12) {
        x = std::atan2(r(2, 1), r(2, 2));
        z = std::atan2(r(1, 0), r(0, 0));
    } else {
        x = std::atan2(-r(1, 2), r(1, 1));  // gimbal lock: z is taken as 0
    }
    return {x * degrees, y * degrees, z * degrees};
}

Matrix3 rotationOf(const std::array<double, 3>& euler)
{
    return (Eigen::AngleAxisd(euler[2] / degrees, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(euler[1] / degrees, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(euler[0] / degrees, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

QString formatNumber(double value)
{
    const QLocale locale;
    QString text = locale.toString(value, 'f', 6);
    text.remove(locale.groupSeparator());
    while (text.endsWith(QLatin1Char('0')))
        text.chop(1);
    if (text.endsWith(locale.decimalPoint()))
        text.chop(locale.decimalPoint().size());
    return text == QLatin1String("-0") ? QStringLiteral("0") : text;
}

QWidget* wrap(QLayout* layout)
{
    auto* widget = new QWidget;
    layout->setContentsMargins(0, 0, 0, 0);
    widget->setLayout(layout);
    return widget;
}

}  // namespace

MatrixEditor::MatrixEditor(QWidget* parent)
    : QWidget(parent), form_(new QFormLayout), mode_(new QComboBox), note_(new QLabel), rawToggle_(new QToolButton),
      rawPanel_(new QWidget), raw_(new QTableWidget(4, 4))
{
    createTriple(position_, QStringLiteral("matrixPosition"), 1e8, 6, 10);
    createTriple(eulerFields_, QStringLiteral("matrixEuler"), 360, 6, 1);
    createTriple(axisFields_, QStringLiteral("matrixAxis"), 1e6, 6, 0.1);
    createTriple(scaleFields_, QStringLiteral("matrixScale"), 1e6, 6, 0.1);
    angleField_ = new NumberSpinBox(-360, 360, 6, 1);
    angleField_->setObjectName(QStringLiteral("matrixAngle"));
    angleField_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
    mode_->setObjectName(QStringLiteral("matrixRotationMode"));
    mode_->addItem(tr("Euler angles (X, then Y, then Z)"));
    mode_->addItem(tr("Axis and angle"));
    mode_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    for (auto* field : eulerFields_)
        field->setToolTip(tr("Degrees. The object turns about the fixed x axis first, then y, then z."));
    angleField_->setToolTip(tr("Degrees, counter-clockwise looking down the axis"));
    eulerRow_ = wrap(tripleRow(eulerFields_[0], eulerFields_[1], eulerFields_[2]));
    axisRow_ = wrap(tripleRow(axisFields_[0], axisFields_[1], axisFields_[2]));
    angleRow_ = angleField_;
    scaleRow_ = wrap(tripleRow(scaleFields_[0], scaleFields_[1], scaleFields_[2]));

    note_->setObjectName(QStringLiteral("matrixNote"));
    note_->setWordWrap(true);
    note_->hide();

    rawToggle_->setObjectName(QStringLiteral("matrixRawToggle"));
    rawToggle_->setText(tr("Edit raw matrix"));
    rawToggle_->setCheckable(true);
    rawToggle_->setAutoRaise(true);
    rawToggle_->setArrowType(Qt::RightArrow);
    rawToggle_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);

    raw_->setObjectName(QStringLiteral("matrixRaw"));
    raw_->setHorizontalHeaderLabels({tr("x"), tr("y"), tr("z"), tr("w")});
    raw_->setVerticalHeaderLabels({tr("X axis"), tr("Y axis"), tr("Z axis"), tr("Translation")});
    raw_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    raw_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    raw_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    raw_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    raw_->setFixedHeight(raw_->horizontalHeader()->sizeHint().height() +
                         4 * raw_->verticalHeader()->defaultSectionSize() + 2 * raw_->frameWidth());
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column) {
            auto* item = new QTableWidgetItem;
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            raw_->setItem(row, column, item);
        }
    auto* caption = new QLabel(tr("Row vectors, as in Open Inventor: a point p goes to p \u00b7 M, so each row is "
                                  "where an axis goes and the last row is the translation."));
    caption->setWordWrap(true);
    auto* rawLayout = new QVBoxLayout(rawPanel_);
    rawLayout->setContentsMargins(0, 0, 0, 0);
    rawLayout->addWidget(caption);
    rawLayout->addWidget(raw_);
    rawPanel_->hide();

    form_->setContentsMargins(0, 0, 0, 0);
    setUpForm(form_);
    form_->addRow(tr("Position (mm):"), wrap(tripleRow(position_[0], position_[1], position_[2])));
    form_->addRow(tr("Rotation:"), mode_);
    form_->addRow(tr("Angles (\u00b0):"), eulerRow_);
    form_->addRow(tr("Axis:"), axisRow_);
    form_->addRow(tr("Angle (\u00b0):"), angleRow_);
    form_->addRow(tr("Scale:"), scaleRow_);
    form_->addRow(note_);
    form_->addRow(rawToggle_);
    form_->addRow(rawPanel_);
    setLayout(form_);

    for (int i = 0; i < 3; ++i) {
        connect(position_[i], &QDoubleSpinBox::valueChanged, this, [this, i](double v) { editPosition(i, v); });
        connect(eulerFields_[i], &QDoubleSpinBox::valueChanged, this,
                [this, i](double v) { editRotation(static_cast<Field>(EulerX + i), v); });
        connect(axisFields_[i], &QDoubleSpinBox::valueChanged, this,
                [this, i](double v) { editRotation(static_cast<Field>(AxisX + i), v); });
        connect(scaleFields_[i], &QDoubleSpinBox::valueChanged, this, [this, i](double v) { editScale(i, v); });
    }
    connect(angleField_, &QDoubleSpinBox::valueChanged, this, [this](double v) { editRotation(Angle, v); });
    connect(mode_, &QComboBox::currentIndexChanged, this, [this] { updateFields(); });
    connect(rawToggle_, &QToolButton::toggled, this, &MatrixEditor::setRawMatrixVisible);
    connect(raw_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (!updating_)
            editRaw(item->row(), item->column());
    });
    decompose();
    updateFields();
}

void MatrixEditor::setMatrix(const Matrix4& matrix)
{
    if (!shown_ || matrix != matrix_) {
        matrix_ = matrix;
        shown_ = true;
        decompose();
    }
    updateFields();
}

void MatrixEditor::setRotationMode(RotationMode mode)
{
    mode_->setCurrentIndex(mode == RotationMode::Euler ? 0 : 1);
}

MatrixEditor::RotationMode MatrixEditor::rotationMode() const
{
    return mode_->currentIndex() == 1 ? RotationMode::AxisAngle : RotationMode::Euler;
}

void MatrixEditor::setRawMatrixVisible(bool visible)
{
    if (rawToggle_->isChecked() != visible)
        rawToggle_->setChecked(visible);
    rawToggle_->setArrowType(visible ? Qt::DownArrow : Qt::RightArrow);
    rawPanel_->setVisible(visible);
}

// The linear part (column vectors) is rotation * scale, found by normalising its columns and
// taking the nearest rotation (polar decomposition), so that approximate matrices from files
// still read as angles.
void MatrixEditor::decompose()
{
    Matrix3 linear;
    for (Eigen::Index r = 0; r < 3; ++r)
        for (Eigen::Index c = 0; c < 3; ++c)
            linear(c, r) = matrix_.at(static_cast<std::size_t>(r), static_cast<std::size_t>(c));
    Eigen::Vector3d scale = linear.colwise().norm().transpose();
    degenerate_ = scale.minCoeff() < 1e-12;
    if (degenerate_) {
        rotation_ = fromEigen(Matrix3::Identity());
        euler_ = {0, 0, 0};
        angle_ = 0;
        scale_ = {scale.x(), scale.y(), scale.z()};
        scaleShown_ = true;
        offBy_ = 1;
        return;
    }
    if (linear.determinant() < 0)
        scale.z() = -scale.z();  // a mirror reads as a negative scale along z
    const Matrix3 normalised = linear * scale.cwiseInverse().asDiagonal();
    const Eigen::JacobiSVD<Matrix3> svd(normalised, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Matrix3 rotation = svd.matrixU() * svd.matrixV().transpose();
    if (rotation.determinant() < 0)  // a flat matrix; the nearest turn will do
        rotation = Matrix3::Identity();
    offBy_ = (rotation * scale.asDiagonal() - linear).cwiseAbs().maxCoeff() / scale.cwiseAbs().maxCoeff();
    rotation_ = fromEigen(rotation);
    scale_ = {scale.x(), scale.y(), scale.z()};
    scaleShown_ = (scale - Eigen::Vector3d::Ones()).cwiseAbs().maxCoeff() > visibleScale;
    euler_ = eulerOf(rotation);
    const Eigen::AngleAxisd turn(rotation);
    angle_ = turn.angle() * degrees;
    if (turn.angle() > 1e-12)
        axis_ = {turn.axis().x(), turn.axis().y(), turn.axis().z()};
}

void MatrixEditor::updateFields()
{
    updating_ = true;
    for (std::size_t i = 0; i < 3; ++i) {
        position_[i]->display(matrix_.at(3, i));
        eulerFields_[i]->display(euler_[i]);
        axisFields_[i]->display(axis_[i]);
        scaleFields_[i]->display(scale_[i]);
    }
    angleField_->display(angle_);
    const bool euler = rotationMode() == RotationMode::Euler;
    form_->setRowVisible(eulerRow_, euler);
    form_->setRowVisible(axisRow_, !euler);
    form_->setRowVisible(angleRow_, !euler);
    form_->setRowVisible(scaleRow_, scaleShown_);
    for (auto* row : {eulerRow_, axisRow_, angleRow_, scaleRow_})
        row->setEnabled(!degenerate_);
    if (degenerate_)
        note_->setText(tr("This matrix flattens the part (a scale of 0): edit it as a raw matrix."));
    else if (offBy_ > visibleError)
        note_->setText(tr("This matrix is not exactly a rotation and a scale (it is %1 % off): changing the "
                          "rotation or the scale makes it one.")
                           .arg(QLocale().toString(offBy_ * 100, 'g', 2)));
    note_->setVisible(degenerate_ || offBy_ > visibleError);
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column) {
            auto* item = raw_->item(row, column);
            const QString text =
                formatNumber(matrix_.at(static_cast<std::size_t>(row), static_cast<std::size_t>(column)));
            if (item->text() != text)
                item->setText(text);
        }
    updating_ = false;
}

void MatrixEditor::editPosition(int axis, double value)
{
    if (updating_)
        return;
    Matrix4 edited = matrix_;
    edited.at(3, static_cast<std::size_t>(axis)) = value;
    emitEdit(edited, PositionX + axis);
}

void MatrixEditor::editRotation(Field field, double value)
{
    if (updating_)
        return;
    Matrix3 rotation;
    if (field >= EulerX && field <= EulerZ) {
        euler_[static_cast<std::size_t>(field - EulerX)] = value;
        rotation = rotationOf(euler_);
        const Eigen::AngleAxisd turn(rotation);
        angle_ = turn.angle() * degrees;
        if (turn.angle() > 1e-12)
            axis_ = {turn.axis().x(), turn.axis().y(), turn.axis().z()};
    } else {
        if (field == Angle)
            angle_ = value;
        else
            axis_[static_cast<std::size_t>(field - AxisX)] = value;
        const Eigen::Vector3d axis(axis_[0], axis_[1], axis_[2]);
        rotation = axis.norm() > 1e-12 ? Matrix3(Eigen::AngleAxisd(angle_ / degrees, axis.normalized()))
                                       : Matrix3::Identity();
        euler_ = eulerOf(rotation);
    }
    rotation_ = fromEigen(rotation);
    composeLinear();
    emitEdit(matrix_, field);
}

void MatrixEditor::editScale(int axis, double value)
{
    if (updating_)
        return;
    scale_[static_cast<std::size_t>(axis)] = value;
    composeLinear();
    emitEdit(matrix_, ScaleX + axis);
}

void MatrixEditor::editRaw(int row, int column)
{
    const auto r = static_cast<std::size_t>(row);
    const auto c = static_cast<std::size_t>(column);
    const QString text = raw_->item(row, column)->text().trimmed();
    if (text == formatNumber(matrix_.at(r, c)))
        return;  // shown as it was: keep the full precision
    bool ok = false;
    double value = QLocale().toDouble(text, &ok);
    if (!ok)
        value = text.toDouble(&ok);
    if (!ok || !std::isfinite(value)) {
        updateFields();
        return;
    }
    Matrix4 edited = matrix_;
    edited.at(r, c) = value;
    matrix_ = edited;
    decompose();
    emitEdit(edited, Raw + row * 4 + column);
}

// Writes rotation * scale into the upper 3x3 of the matrix, keeping its last row and column.
void MatrixEditor::composeLinear()
{
    const Matrix3 linear = toEigen(rotation_) * Eigen::Vector3d(scale_[0], scale_[1], scale_[2]).asDiagonal();
    for (Eigen::Index r = 0; r < 3; ++r)
        for (Eigen::Index c = 0; c < 3; ++c)
            matrix_.at(static_cast<std::size_t>(r), static_cast<std::size_t>(c)) = linear(c, r);
    offBy_ = 0;
}

void MatrixEditor::emitEdit(const Matrix4& matrix, int field)
{
    matrix_ = matrix;
    updateFields();
    emit edited(matrix_, field);
}

}  // namespace somod::editor
