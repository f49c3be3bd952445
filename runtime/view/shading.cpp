#include "shading.h"

#include <Qt3DCore/QEntity>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QGraphicsApiFilter>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTechnique>

namespace somod::view {
namespace {

// Qt3D fills `lights` and `lightCount` from the scene's light components, as for its own
// shaders (light.inc.frag); the view has directional lights only, so other kinds are not lit.
const char* const lightUniforms = R"(
const int MAX_LIGHTS = 8;
const int TYPE_DIRECTIONAL = 1;
struct Light {
    int type;
    vec3 position;
    vec3 color;
    float intensity;
    vec3 direction;
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
    float cutOffAngle;
};
uniform Light lights[MAX_LIGHTS];
uniform int lightCount;
)";

const char* const vertexShader = R"(
in vec3 vertexPosition;
in vec3 vertexNormal;
in vec4 placementColumn0;
in vec4 placementColumn1;
in vec4 placementColumn2;
in vec4 placementColumn3;
#ifdef SKINNED
in float vertexJoint;
uniform mat4 joints[MAX_JOINTS];
#endif
uniform mat4 modelMatrix;
uniform mat3 modelNormalMatrix;
uniform mat4 viewProjectionMatrix;
uniform vec3 eyePosition;
uniform vec3 ka;
uniform vec3 kd;
uniform vec3 ks;
uniform float shininess;
out vec3 lit;
void main()
{
    mat4 placement = mat4(placementColumn0, placementColumn1, placementColumn2, placementColumn3);
#ifdef SKINNED
    // Rigid pieces: each vertex moves with one joint's frame.
    mat4 joint = joints[int(vertexJoint + 0.5)];
    vec4 world = placement * modelMatrix * joint * vec4(vertexPosition, 1.0);
    vec3 n = normalize(mat3(placement) * modelNormalMatrix * mat3(joint) * vertexNormal);
#else
    vec4 world = placement * modelMatrix * vec4(vertexPosition, 1.0);
    vec3 n = normalize(mat3(placement) * modelNormalMatrix * vertexNormal);
#endif
    vec3 view = normalize(eyePosition - world.xyz);
    vec3 diffuse = vec3(0.0);
    vec3 specular = vec3(0.0);
    for (int i = 0; i < lightCount; ++i) {
        if (lights[i].type != TYPE_DIRECTIONAL)
            continue;
        vec3 s = normalize(-lights[i].direction);
        float sDotN = max(dot(s, n), 0.0);
        diffuse += lights[i].intensity * sDotN * lights[i].color;
        if (sDotN > 0.0)
            specular += lights[i].intensity * (shininess + 2.0) / 2.0
                      * pow(max(dot(reflect(-s, n), view), 0.0), shininess) * lights[i].color;
    }
    lit = (ka + diffuse) * kd + specular * ks;
    gl_Position = viewProjectionMatrix * world;
}
)";

const char* const fragmentShader = R"(
in vec3 lit;
out vec4 fragColor;
void main()
{
    fragColor = vec4(lit, 1.0);
}
)";

QByteArray shader(const char* body, bool withLights, bool skinned)
{
    QByteArray text("#version 150 core\n");
    if (skinned)
        text += "#define SKINNED\n#define MAX_JOINTS " + QByteArray::number(maxSkinJoints) + "\n";
    return text + (withLights ? lightUniforms : "") + body;
}

}  // namespace

Qt3DRender::QEffect* makeShadedEffect(float shininess, const QColor& specular, Qt3DCore::QNode* parent, bool skinned)
{
    using namespace Qt3DRender;
    auto* effect = new QEffect(parent);
    // OpenGL 3.2 and later, core and compatibility contexts alike (a technique no context
    // matches draws nothing).
    for (const auto profile : {QGraphicsApiFilter::CoreProfile, QGraphicsApiFilter::CompatibilityProfile}) {
        auto* technique = new QTechnique(effect);
        technique->graphicsApiFilter()->setApi(QGraphicsApiFilter::OpenGL);
        technique->graphicsApiFilter()->setProfile(profile);
        technique->graphicsApiFilter()->setMajorVersion(3);
        technique->graphicsApiFilter()->setMinorVersion(2);
        auto* pass = new QRenderPass(technique);
        auto* program = new QShaderProgram(pass);
        program->setVertexShaderCode(shader(vertexShader, true, skinned));
        program->setFragmentShaderCode(shader(fragmentShader, false, false));
        pass->setShaderProgram(program);
        technique->addRenderPass(pass);
        effect->addTechnique(technique);
    }
    effect->addParameter(new QParameter(QStringLiteral("shininess"), shininess, effect));
    effect->addParameter(new QParameter(QStringLiteral("ks"), specular, effect));
    return effect;
}

void ShadedColor::set(const QColor& color) const
{
    diffuse->setValue(color);
    ambient->setValue(QColor::fromRgbF(color.redF() * 0.35f, color.greenF() * 0.35f, color.blueF() * 0.35f));
}

QColor ShadedColor::color() const
{
    return diffuse->value().value<QColor>();
}

ShadedColor addShadedMaterial(Qt3DCore::QEntity* entity, Qt3DRender::QEffect* effect, const QColor& color,
                              Qt3DRender::QParameter* extra)
{
    auto* material = new Qt3DRender::QMaterial(entity);
    material->setEffect(effect);
    const ShadedColor shaded{new Qt3DRender::QParameter(QStringLiteral("kd"), QColor(), material),
                             new Qt3DRender::QParameter(QStringLiteral("ka"), QColor(), material)};
    material->addParameter(shaded.diffuse);
    material->addParameter(shaded.ambient);
    if (extra)
        material->addParameter(extra);
    entity->addComponent(material);
    shaded.set(color);
    return shaded;
}

}  // namespace somod::view
