// The glTF material inputs of docs/shading.md ("Inputs at a pixel") at a fragment, shared by
// the G-buffer pass (gbuffer.frag), which packs them, and the forward pass (forward.frag),
// which shades them: textures through KHR_texture_transform, the shading normal, the local
// thickness. Needs scene_data.glsl, brdf.glsl (with anisotropy.glsl), clearcoat.glsl, sheen.glsl and iridescence.glsl. Specialisation constants 0-4 are this file's.
// The drawn material's textures, one per SLOT_* (a placeholder where it has none). lavapipe
// cannot index sampler arrays dynamically, so each draw binds its material's set.
layout(set = MATERIAL_SET, binding = BINDING_SLOT_TEXTURES) uniform sampler2D slotTextures[SLOT_COUNT];

layout(push_constant) uniform Draw {
  int material;
  int alphaBlend;  // forward pass: alphaMode BLEND (else alpha does not blend)
} draw;

// What this draw reads. A varying that is not read is linked away, and each one fewer makes
// llvmpipe's triangle setup cheaper (four fewer: ~18 % of the pass on a model with only normals).
layout(constant_id = 0) const bool TEXTURED = true;          // the material has a texture
layout(constant_id = 1) const bool VERTEX_COLOR = true;      // the primitive has COLOR_0
layout(constant_id = 2) const bool VERTEX_THICKNESS = true;  // the thickness comes from _THICKNESS
layout(constant_id = 3) const bool MESH_TANGENTS = true;     // a normal map with the mesh's tangents
layout(constant_id = 4) const bool DERIVATIVE_FRAME = true;  // a normal map without them

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec4 inUv;
layout(location = 4) in vec4 inColor;
layout(location = 5) in vec3 inThickness;

bool hasTexture(TextureSlot s) { return s.indexTexCoord.x >= 0; }

// Screen derivatives of both UV sets, taken once at the top of main() in uniform control
// flow. Derivatives of anything computed from the material table would be wrong: on
// lavapipe a helper invocation reads zeros from storage buffers, so next to every triangle
// edge the transformed UV of the neighbouring lane is 0 and the mip level explodes.
vec4 uvDx, uvDy;
vec3 positionDx, positionDy;
float facing = 1.0;  // -1 on a double-sided material's back face, whose normal is turned to the viewer

vec2 slotUv(TextureSlot s) {
  vec3 uv = vec3(s.indexTexCoord.y == 0 ? inUv.xy : inUv.zw, 1.0);
  return vec2(dot(s.uvRow0.xyz, uv), dot(s.uvRow1.xyz, uv));
}

// KHR_texture_transform's linear part, applied to the derivatives of the raw UV.
vec2 slotDerivative(TextureSlot s, vec4 d) {
  vec2 raw = s.indexTexCoord.y == 0 ? d.xy : d.zw;
  return vec2(dot(s.uvRow0.xy, raw), dot(s.uvRow1.xy, raw));
}

vec4 sampleSlot(sampler2D tex, TextureSlot s) {
  return textureGrad(tex, slotUv(s), slotDerivative(s, uvDx), slotDerivative(s, uvDy));
}

// SLOT must be a constant: it indexes the sampler array.
#define SAMPLE_SLOT(m, SLOT, fallback) \
  ((TEXTURED && hasTexture(m.slots[SLOT])) ? sampleSlot(slotTextures[SLOT], m.slots[SLOT]) : (fallback))

vec3 safeNormalize(vec3 v) {
  float len = length(v);
  return len > 0.0 ? v / len : vec3(0.0);
}

// The tangent frame about the interpolated normal n (turned to the viewer on a double-sided
// back face) that the texture of slot s is mapped in, as glTF defines it and the Sample Viewer
// builds it: t along the mesh's TANGENT or, without it, along dp/du of the slot's UV from
// screen derivatives; b = (n x t) w; on a back face t and b turned with n, so that the frame
// keeps its handedness. Only where MESH_TANGENTS or DERIVATIVE_FRAME is set.
void tangentFrame(TextureSlot s, vec3 n, out vec3 t, out vec3 b) {
  vec3 along = inTangent.xyz;
  float handedness = inTangent.w;
  if (!MESH_TANGENTS) {
    vec2 duv1 = slotDerivative(s, uvDx), duv2 = slotDerivative(s, uvDy);
    float det = duv1.x * duv2.y - duv2.x * duv1.y;
    along = det != 0.0 ? (duv2.y * positionDx - duv1.y * positionDy) / det : vec3(0.0);
    handedness = 1.0;
  }
  vec3 t0 = safeNormalize(along - n * dot(n, along));
  t = facing * t0;
  b = cross(n, t0) * handedness;
}

// A normal map's normal (the base's N, or the clear coat's): the interpolated normal n mapped
// through its tangent frame; n itself without a map.
vec3 mappedNormal(sampler2D map, TextureSlot s, float scale, vec3 n) {
  if (!(MESH_TANGENTS || DERIVATIVE_FRAME) || !hasTexture(s) || dot(n, n) == 0.0) return n;
  vec3 tn = sampleSlot(map, s).xyz * 2.0 - 1.0;
  tn.xy *= scale;
  vec3 t, b;
  tangentFrame(s, n, t, b);
  vec3 mapped = safeNormalize(t * tn.x + b * tn.y + n * tn.z);
  return dot(mapped, mapped) > 0.0 ? mapped : n;
}

// KHR_materials_volume's Beer-Lambert factor (scene.md): attenuationColor ^ (thickness / attenuationDistance).
vec3 volumeAttenuation(MaterialData m) {
  float thickness = m.volumeThickness * SAMPLE_SLOT(m, SLOT_THICKNESS, vec4(1.0)).g;
  float distance = m.attenuationDistance;
  return distance > 0.0 ? pow(max(m.thickness, vec3(1e-30)), vec3(thickness / distance)) : vec3(1.0);
}

// Local thickness t (shading.md): map, vertex attribute, constant or Beer-Lambert.
vec3 localThickness(MaterialData m) {
  int mode = m.thicknessMode;
  vec3 t = vec3(0.0);
  if (mode == THICKNESS_CONSTANT) t = m.thickness;
  else if (mode == THICKNESS_TEXTURE) t = SAMPLE_SLOT(m, SLOT_THICKNESS, vec4(1.0)).rgb;
  else if (VERTEX_THICKNESS && mode == THICKNESS_VERTEX) t = inThickness;
  else if (mode == THICKNESS_VOLUME) t = volumeAttenuation(m);
  return clamp(t, 0.0, 1.0) * m.tint;
}

// (F1) The dielectric's specular reflectance: rgb f0 = min(f0_ior x specularColor, 1) x specular,
// a f90 = specular (KHR_materials_ior, KHR_materials_specular).
vec4 dielectricSpecular(MaterialData m) {
  float specular = m.specular * SAMPLE_SLOT(m, SLOT_SPECULAR, vec4(1.0)).a;
  vec3 f0 = min(m.specularColor * SAMPLE_SLOT(m, SLOT_SPECULAR_COLOR, vec4(1.0)).rgb, vec3(1.0));
  return vec4(f0 * specular, specular);
}

struct Surface {
  vec4 baseColor;  // factor x texture x vertex colour; alpha
  vec3 N;          // shading normal, facing the viewer on a double-sided material's back
  float metallic, roughness, occlusion;
  vec3 emission;
  vec4 dielectric;  // (F1)
  Clearcoat coat;   // (C0)
  Sheen sheen;      // (H0)
  vec4 iridescence;  // (K0, K1): rgb the film's Fresnel at N.V, a its strength; 0 without a film
  Anisotropy anisotropy;  // (N0)
};

// (C0) The clear coat: its strength, roughness and normal, mapped by its own normal map only
// (the base's normal map is under it).
Clearcoat clearcoatOf(MaterialData m, vec3 n) {
  if (m.clearcoat <= 0.0) return Clearcoat(0.0, 0.0, n);
  return Clearcoat(clamp(m.clearcoat * SAMPLE_SLOT(m, SLOT_CLEARCOAT, vec4(1.0)).r, 0.0, 1.0),
                   clamp(m.clearcoatRoughness * SAMPLE_SLOT(m, SLOT_CLEARCOAT_ROUGHNESS, vec4(1.0)).g, 0.0, 1.0),
                   mappedNormal(slotTextures[SLOT_CLEARCOAT_NORMAL], m.slots[SLOT_CLEARCOAT_NORMAL], m.clearcoatNormalScale, n));
}

// (H0) The sheen: its colour (sRGB texture) and roughness (the alpha of its texture).
Sheen sheenOf(MaterialData m) {
  if (m.sheenColor == vec3(0.0)) return Sheen(vec3(0.0), 0.0);
  return Sheen(clamp(m.sheenColor * SAMPLE_SLOT(m, SLOT_SHEEN_COLOR, vec4(1.0)).rgb, 0.0, 1.0),
               clamp(m.sheenRoughness * SAMPLE_SLOT(m, SLOT_SHEEN_ROUGHNESS, vec4(1.0)).a, 0.0, 1.0));
}

// (K0, K1) The thin film: its strength, and its Fresnel at N.V over the base's reflectance (F2).
vec4 iridescenceOf(MaterialData m, Surface s) {
  if (m.iridescence <= 0.0) return vec4(0.0);
  float strength = clamp(m.iridescence * SAMPLE_SLOT(m, SLOT_IRIDESCENCE, vec4(1.0)).r, 0.0, 1.0);
  float thickness = mix(m.iridescenceThicknessMinimum, m.iridescenceThicknessMaximum, SAMPLE_SLOT(m, SLOT_IRIDESCENCE_THICKNESS, vec4(1.0)).g);
  float NdotV = clamp(dot(s.N, viewVector(inPosition)), 0.0, 1.0);
  Reflectance r = reflectance(s.baseColor.rgb, s.metallic, s.dielectric);
  return vec4(thinFilmFresnel(NdotV, m.iridescenceIor, thickness, r.f0), strength);
}

// (N0) The anisotropy: strength x the texture's b; the direction, the texture's rg in [-1, 1]
// (the tangent without it) turned by anisotropyRotation, through the tangent frame of the
// interpolated normal n into the shading normal N's tangent plane. None without a frame (a
// point or a line).
Anisotropy anisotropyOf(MaterialData m, vec3 N, vec3 n) {
  if (m.anisotropy <= 0.0 || !(MESH_TANGENTS || DERIVATIVE_FRAME) || dot(n, n) == 0.0) return NO_ANISOTROPY;
  TextureSlot slot = m.slots[SLOT_ANISOTROPY];
  vec3 texel = SAMPLE_SLOT(m, SLOT_ANISOTROPY, vec4(1.0, 0.5, 1.0, 1.0)).rgb;
  vec2 u = texel.rg * 2.0 - 1.0;
  u = dot(u, u) > 0.0 ? normalize(u) : vec2(1.0, 0.0);
  vec2 c = m.anisotropyRotation;
  vec2 direction = vec2(c.x * u.x - c.y * u.y, c.y * u.x + c.x * u.y);
  vec3 t, b;
  tangentFrame(slot, n, t, b);
  return anisotropyAbout(N, clamp(m.anisotropy * texel.b, 0.0, 1.0), t * direction.x + b * direction.y);
}

// Must be called at the top of main(), in uniform control flow: it takes the derivatives.
Surface materialSurface(MaterialData m) {
  if (TEXTURED || DERIVATIVE_FRAME) {  // a frame without mesh tangents is the UV's (tangentFrame)
    uvDx = dFdx(inUv);
    uvDy = dFdy(inUv);
  }
  if (DERIVATIVE_FRAME) {
    positionDx = dFdx(inPosition);
    positionDy = dFdy(inPosition);
  }
  Surface s;
  s.baseColor = m.baseColorFactor * SAMPLE_SLOT(m, SLOT_BASE_COLOR, vec4(1.0)) * (VERTEX_COLOR ? inColor : vec4(1.0));
  vec3 n = safeNormalize(inNormal);
  if (dot(n, n) == 0.0) n = viewVector(inPosition);  // a point or line without normals faces the viewer
  if (!gl_FrontFacing && m.doubleSided != 0) facing = -1.0;  // double-sided: face the viewer
  n *= facing;
  s.N = mappedNormal(slotTextures[SLOT_NORMAL], m.slots[SLOT_NORMAL], m.normalScale, n);
  vec4 mr = SAMPLE_SLOT(m, SLOT_METALLIC_ROUGHNESS, vec4(1.0));
  s.metallic = clamp(m.metallic * mr.b, 0.0, 1.0);
  s.roughness = clamp(m.roughness * mr.g, 0.0, 1.0);
  s.occlusion = clamp(1.0 + m.occlusionStrength * (SAMPLE_SLOT(m, SLOT_OCCLUSION, vec4(1.0)).r - 1.0), 0.0, 1.0);
  s.emission = m.emissive * SAMPLE_SLOT(m, SLOT_EMISSIVE, vec4(1.0)).rgb;
  s.dielectric = dielectricSpecular(m);
  s.coat = clearcoatOf(m, n);
  s.sheen = sheenOf(m);
  s.iridescence = iridescenceOf(m, s);
  s.anisotropy = anisotropyOf(m, s.N, n);
  return s;
}
