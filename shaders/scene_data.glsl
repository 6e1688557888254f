// The data every pass shares, laid out std140/std430 exactly as renderer/gpu/gpu_types.h.
#include "gpu_interface.h"

struct TextureSlot {
  ivec4 indexTexCoord;  // x: >= 0 when the material has this texture, y: texCoord set
  vec4 uvRow0;          // KHR_texture_transform, uv' = (dot(row0.xyz, (uv,1)), dot(row1.xyz, (uv,1)))
  vec4 uvRow1;
};

// The translucency term's parameters (shading.md T1; the talk's iLTPower, fLTDistortion,
// fLTAmbient, fLTScale).
struct TranslucencyParams {
  float power;
  float distortion;
  float ambient;
  float scale;
};

struct MaterialData {
  vec4 baseColorFactor;
  vec3 emissive;            // factor x strength
  float alphaCutoff;        // < 0: opaque
  float metallic;
  float roughness;
  float normalScale;
  float occlusionStrength;
  TranslucencyParams translucency;
  vec3 tint;
  int thicknessMode;        // THICKNESS_*
  vec3 wrap;                // shading.md T5, per channel
  float diffuseScale;       // c_diff's factor for a translucent material (shading.md, Inputs)
  vec3 thickness;           // the constant t, or the attenuation colour (volume)
  float volumeThickness;    // volume: thicknessFactor
  float attenuationDistance;  // volume: 0 is unlimited
  int doubleSided;          // 1: a back face turns its normal to the viewer
  int unlit;                // 1: KHR_materials_unlit, drawn as its base colour
  float transmission;       // KHR_materials_transmission's factor (x its texture's r)
  vec3 specularColor;       // shading.md F1: f0_ior x specularColorFactor (x its texture, then at most 1)
  float specular;           // F1: specularFactor (x its texture's alpha)
  float clearcoat;          // C0: clearcoatFactor (x its texture's r); 0 without a coat
  float clearcoatRoughness; // C0: clearcoatRoughnessFactor (x its texture's g)
  float clearcoatNormalScale;
  int alphaBlend;           // 1: alphaMode BLEND, as the scene resolves it (the forward pass blends by alpha)
  vec3 sheenColor;          // H0: sheenColorFactor (x its texture's rgb); black without a sheen
  float sheenRoughness;     // H0: sheenRoughnessFactor (x its texture's a)
  float iridescence;        // K0: iridescenceFactor (x its texture's r); 0 without a film
  float iridescenceIor;     // K0: the film's index
  float iridescenceThicknessMinimum, iridescenceThicknessMaximum;  // K0: nm, mixed by its texture's g
  vec2 anisotropyRotation;  // N0: cos and sin of anisotropyRotation
  float anisotropy;         // N0: anisotropyStrength (x its texture's b); 0 without anisotropy
  float unused;
  TextureSlot slots[SLOT_COUNT];
};

// Four vec4s rather than named scalars: llvmpipe loads every member of a light for every
// pixel, and ten members cost the lighting pass 1.2-1.7 ms more than four at 512^2 with three
// lights (build/bench/render_bench).
struct LightData {
  vec4 positionAndType;               // xyz: position; w: LIGHT_*, as a float
  vec4 directionAndRange;             // xyz: unit direction the light travels; w: range (0: unlimited)
  vec4 radianceAndTranslucencyScale;  // rgb: color x intensity; w: translucencyScale
  vec4 cone;                          // x: cos(outer), y: cos(inner), z: first shadow view (-1: casts none), w: its views (1 or 6)
};

// One shadow map's view (shading.md S1): world to the map's clip space (reversed Z), and the
// size of one of its texels in world units, at unit distance from the light where the view
// is a perspective one (its texels grow with distance), else everywhere.
struct ShadowView {
  mat4 viewProjection;
  vec4 texel;  // x: texel size; y: 1 perspective, 0 orthographic; z: the map's texels on a side
};

layout(std140, set = 0, binding = BINDING_FRAME) uniform Frame {
  mat4 viewProjection;
  mat4 inverseViewProjection;
  vec3 eye;                  // camera position
  float orthographic;        // 1 when orthographic, else 0
  vec3 forward;              // unit view direction
  float pointSize;           // a point's diameter in the G-buffer's pixels (renderer/gpu/point_and_line_sizes.h)
  vec3 ambient;              // ambient color x intensity
  float minLightDistanceSq;  // (1e-4 R)^2: the closest a light may be, so E stays finite
  uvec2 size;                // width, height of the G-buffer
  uint lightCount;
  uint unused1;
  vec4 environment;          // x, y: cos, sin of its rotation; z: intensity; w: roughness 1's mip level
  vec4 irradianceSh[9];      // rgb: E(n)/pi's SH coefficients (shading.md I1)
} frame;

layout(std430, set = 0, binding = BINDING_MATERIALS) restrict readonly buffer Materials { MaterialData materials[]; };

// V of shading.md: the unit vector from p to the eye; minus the view direction for an
// orthographic camera, or where p is the eye.
vec3 viewVector(vec3 p) {
  if (frame.orthographic != 0.0) return -frame.forward;
  vec3 v = frame.eye - p;
  float len = length(v);
  return len > 0.0 ? v / len : -frame.forward;
}
