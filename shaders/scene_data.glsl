// The data every pass shares, laid out std140/std430 exactly as renderer/gpu_types.h.

struct TextureSlot {
  ivec4 indexTexCoord;  // x: >= 0 when the material has this texture, y: texCoord set
  vec4 uvRow0;          // KHR_texture_transform, uv' = (dot(row0.xyz, (uv,1)), dot(row1.xyz, (uv,1)))
  vec4 uvRow1;
};

const int SLOT_BASE_COLOR = 0;
const int SLOT_METALLIC_ROUGHNESS = 1;
const int SLOT_NORMAL = 2;
const int SLOT_OCCLUSION = 3;
const int SLOT_EMISSIVE = 4;
const int SLOT_THICKNESS = 5;

const int THICKNESS_NONE = 0;      // not translucent
const int THICKNESS_CONSTANT = 1;
const int THICKNESS_TEXTURE = 2;
const int THICKNESS_VERTEX = 3;
const int THICKNESS_VOLUME = 4;    // KHR_materials_volume, Beer-Lambert

struct MaterialData {
  vec4 baseColorFactor;
  vec4 emissive;        // rgb: factor x strength; w: alpha cutoff (< 0: opaque)
  vec4 pbr;             // metallic, roughness, normal scale, occlusion strength
  vec4 translucency;    // power, distortion, ambient, scale
  vec4 tint;            // rgb: tint; w: thickness mode (THICKNESS_*)
  vec4 thickness;       // rgb: constant, or attenuation colour (volume); w: thickness factor (volume)
  vec4 volume;          // x: attenuation distance (0: unlimited), y: double-sided
  TextureSlot slots[6];
};

struct LightData {
  vec4 positionType;     // xyz: position; w: 0 directional, 1 point, 2 spot
  vec4 directionRange;   // xyz: unit direction the light travels; w: range (0: unlimited)
  vec4 radiance;         // rgb: color x intensity; w: translucencyScale
  vec4 spot;             // x: cos(outer), y: cos(inner)
};

layout(std140, set = 0, binding = 0) uniform Frame {
  mat4 viewProjection;
  mat4 inverseViewProjection;
  vec4 eye;              // xyz: camera position; w: 1 when orthographic
  vec4 forward;          // xyz: unit view direction
  vec4 ambient;          // rgb: ambient color x intensity; w: (1e-4 R)^2, the closest a light may be
  uvec4 size;            // width, height of the G-buffer; light count
} frame;

layout(std430, set = 0, binding = 1) restrict readonly buffer Materials { MaterialData materials[]; };
