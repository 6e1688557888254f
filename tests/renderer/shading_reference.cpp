#include "shading_reference.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lucent::reference {
namespace {

glm::dvec3 unit(glm::dvec3 v) {
  const double l = glm::length(v);
  return l > 0 ? v / l : glm::dvec3(0);
}

// E and L for light k: docs/shading.md (L1) directional, (L2) point and spot, (L3) the cone.
glm::dvec3 irradiance(const Light& light, glm::dvec3 p, double minDistance, glm::dvec3& L) {
  if (light.type == LightType::Directional) {
    L = -unit(light.direction);
    return light.radiantColor;
  }
  const double d = glm::length(light.position - p);
  L = d > 0 ? (light.position - p) / d : glm::dvec3(0);
  double win = 1;
  if (light.range > 0) win = std::clamp(1 - std::pow(d / light.range, 4), 0.0, 1.0);
  glm::dvec3 E = light.radiantColor * win / std::max(d * d, minDistance * minDistance);
  if (light.type == LightType::Spot) {
    const double cd = glm::dot(unit(light.direction), -L);
    const double s = std::clamp((cd - light.cosOuter) / std::max(light.cosInner - light.cosOuter, 1e-7), 0.0, 1.0);
    E *= s * s;
  }
  return E;
}

// (K1) The thin film's Fresnel at cos(theta_1) over a base of reflectance f0 (Belcour and Barla 2017).
glm::dvec3 thinFilmFresnel(double cos1, double filmIor, double thickness, glm::dvec3 f0) {
  const double t = std::clamp(thickness / 0.03, 0.0, 1.0);
  const double n2 = 1 + (filmIor - 1) * t * t * (3 - 2 * t);  // smoothstep(0, 0.03, d)
  const double sin2 = (1 - cos1 * cos1) / (n2 * n2);
  if (sin2 >= 1) return glm::dvec3(1);
  const double cos2 = std::sqrt(1 - sin2);
  auto schlick = [](auto r0, double c) { return r0 + (1.0 - r0) * std::pow(1 - c, 5); };
  const double r12 = schlick(std::pow((n2 - 1) / (n2 + 1), 2), cos1), t121 = 1 - r12;
  const double phi21 = n2 < 1 ? 0 : std::numbers::pi;
  glm::dvec3 r23, phi, n3;
  for (int c = 0; c < 3; ++c) {
    const double root = std::sqrt(std::clamp(f0[c], 0.0, 0.9999));
    n3[c] = (1 + root) / (1 - root);
    r23[c] = schlick(std::pow((n3[c] - n2) / (n3[c] + n2), 2), cos2);
    phi[c] = phi21 + (n3[c] < n2 ? std::numbers::pi : 0);
  }
  const double opd = 2 * n2 * thickness * cos2;
  const glm::dvec3 r123 = glm::clamp(r12 * r23, 1e-5, 0.9999);
  const glm::dvec3 rs = t121 * t121 * r23 / (1.0 - r123);
  glm::dvec3 reflected = r12 + rs, cm = rs - t121;
  // The sensitivity's Fourier transform (Belcour and Barla's Gaussian fit of CIE XYZ), to Rec. 709.
  auto sensitivity = [](double path, glm::dvec3 shift) {
    const double phase = 2 * std::numbers::pi * path * 1e-9;
    const glm::dvec3 val(5.4856e-13, 4.4201e-13, 5.2481e-13), pos(1.6810e+06, 1.7953e+06, 2.2084e+06),
        var(4.3278e+09, 9.3046e+09, 6.6121e+09);
    glm::dvec3 xyz;
    for (int c = 0; c < 3; ++c)
      xyz[c] = val[c] * std::sqrt(2 * std::numbers::pi * var[c]) * std::cos(pos[c] * phase + shift[c]) * std::exp(-phase * phase * var[c]);
    xyz.x += 9.7470e-14 * std::sqrt(2 * std::numbers::pi * 4.5282e+09) * std::cos(2.2399e+06 * phase + shift.x) *
             std::exp(-4.5282e+09 * phase * phase);
    xyz /= 1.0685e-7;
    return glm::dvec3(3.2404542 * xyz.x - 1.5371385 * xyz.y - 0.4985314 * xyz.z, -0.9692660 * xyz.x + 1.8760108 * xyz.y + 0.0415560 * xyz.z,
                      0.0556434 * xyz.x - 0.2040259 * xyz.y + 1.0572252 * xyz.z);
  };
  for (int m = 1; m <= 2; ++m) {
    cm *= glm::sqrt(r123);
    reflected += cm * 2.0 * sensitivity(m * opd, double(m) * phi);
  }
  return glm::clamp(reflected, 0.0, 1.0);
}

// docs/shading.md (F1)-(F2): the specular reflectance at normal and grazing incidence; (K0)-(K1)
// the thin film's Fresnel at N.V and its strength.
struct Reflectance {
  glm::dvec3 f0, f90;
  glm::dvec3 film{0};
  double filmStrength = 0;
};
Reflectance reflectance(const SurfaceInputs& s, double NdotV) {
  const double r = (s.ior - 1) / (s.ior + 1);
  const glm::dvec3 dielectricF0 = glm::min(r * r * s.specularColor, glm::dvec3(1)) * s.specular;
  Reflectance out{glm::mix(dielectricF0, s.baseColor, s.metallic), glm::mix(glm::dvec3(s.specular), glm::dvec3(1), s.metallic)};
  if (s.iridescence > 0) out = {out.f0, out.f90, thinFilmFresnel(NdotV, s.iridescenceIor, s.iridescenceThickness, out.f0), s.iridescence};
  return out;
}

// (N0) The anisotropy's frame: T the mesh's tangent turned by the rotation towards its
// bitangent, in N's tangent plane; B = N x T.
struct Anisotropy {
  double strength = 0;
  glm::dvec3 T{0}, B{0};
};
Anisotropy anisotropyOf(const SurfaceInputs& s, glm::dvec3 N) {
  const glm::dvec3 t = unit(glm::dvec3(s.tangent) - N * glm::dot(N, glm::dvec3(s.tangent)));
  const glm::dvec3 b = glm::cross(N, t) * s.tangent.w;
  const glm::dvec3 T = unit(std::cos(s.anisotropyRotation) * t + std::sin(s.anisotropyRotation) * b);
  if (s.anisotropy <= 0 || glm::length(T) == 0) return {};
  return {s.anisotropy, T, glm::cross(N, T)};
}

// (N1)-(N3): the anisotropic GGX lobe without its Fresnel, in Burley's form of the distribution,
// 1 / (pi alpha_t alpha_b ((T.H / alpha_t)^2 + (B.H / alpha_b)^2 + (N.H)^2)^2).
double anisotropicLobe(glm::dvec3 N, glm::dvec3 V, glm::dvec3 L, glm::dvec3 H, const Anisotropy& a, double alpha) {
  const double ab = std::clamp(alpha, 1e-3, 1.0), at = ab + (1 - ab) * a.strength * a.strength;
  const double th = glm::dot(a.T, H) / at, bh = glm::dot(a.B, H) / ab, nh = std::clamp(glm::dot(N, H), 0.0, 1.0);
  const double k = th * th + bh * bh + nh * nh;
  const double D = k > 0 ? 1 / (std::numbers::pi * at * ab * k * k) : 0;
  const double NdotL = std::clamp(glm::dot(N, L), 0.0, 1.0), NdotV = std::clamp(glm::dot(N, V), 0.0, 1.0);
  auto lambdaRoot = [&](glm::dvec3 w, double NdotW) {
    const double tw = at * glm::dot(a.T, w), bw = ab * glm::dot(a.B, w);
    return std::sqrt(tw * tw + bw * bw + NdotW * NdotW);
  };
  const double den = NdotL * lambdaRoot(V, NdotV) + NdotV * lambdaRoot(L, NdotL);
  return D * (den > 0 ? std::min(0.5 / den, 1.0) : 0);
}

// (N4) The normal the environment reflects V about: N towards the normal of the plane of B
// and V by (1 - strength (1 - roughness))^4.
glm::dvec3 bentNormal(glm::dvec3 N, glm::dvec3 V, const Anisotropy& a, double roughness) {
  if (a.strength <= 0) return N;
  const double bend = std::pow(1 - a.strength * (1 - roughness), 4);
  const glm::dvec3 bent = glm::mix(glm::cross(glm::cross(a.B, V), a.B), N, bend);
  return glm::length(bent) > 0 ? unit(bent) : N;
}

// (D4) x (D5): the GGX lobe without its Fresnel.
double ggxLobe(double NdotH, double NdotL, double NdotV, double alpha) {
  const double a2 = alpha * alpha;
  const double dd = NdotH * NdotH * (a2 - 1) + 1;
  const double D = std::numbers::pi * dd * dd > 0 ? a2 / (std::numbers::pi * dd * dd) : 0;
  const double den = NdotL * std::sqrt(NdotV * NdotV * (1 - a2) + a2) + NdotV * std::sqrt(NdotL * NdotL * (1 - a2) + a2);
  return D * (den > 0 ? 0.5 / den : 0);
}

// docs/shading.md (D1)-(D6): the glTF BRDF times E and NdotL.
glm::dvec3 brdfDirect(glm::dvec3 N, glm::dvec3 V, glm::dvec3 L, glm::dvec3 E, glm::dvec3 cDiff, const Reflectance& f, double alpha,
                      const Anisotropy& a) {
  const double NdotL = std::clamp(glm::dot(N, L), 0.0, 1.0);
  if (NdotL <= 0) return glm::dvec3(0);
  const double NdotV = std::clamp(glm::dot(N, V), 0.0, 1.0);
  const glm::dvec3 H = glm::length(L + V) > 0 ? unit(L + V) : N;
  const glm::dvec3 F = f.f0 + (f.f90 - f.f0) * std::pow(1 - std::abs(glm::dot(V, H)), 5);
  // (K2) the film's Fresnel mixed in, the diffuse term's by its brightest channel.
  const glm::dvec3 Fs = glm::mix(F, f.film, f.filmStrength);
  const glm::dvec3 Fd = glm::mix(F, glm::dvec3(std::max({f.film.r, f.film.g, f.film.b})), f.filmStrength);
  const glm::dvec3 fDiffuse = (1.0 - Fd) * cDiff / std::numbers::pi;
  const double lobe =
      a.strength > 0 ? anisotropicLobe(N, V, L, H, a, alpha) : ggxLobe(std::clamp(glm::dot(N, H), 0.0, 1.0), NdotL, NdotV, alpha);
  return (fDiffuse + Fs * lobe) * E * NdotL;
}

// (C2) the clear coat's lobe at its normal, times E and N_c.L.
glm::dvec3 clearcoatDirect(glm::dvec3 Nc, glm::dvec3 V, glm::dvec3 L, glm::dvec3 E, double roughness) {
  const double NdotL = std::clamp(glm::dot(Nc, L), 0.0, 1.0);
  if (NdotL <= 0) return glm::dvec3(0);
  const glm::dvec3 H = glm::length(L + V) > 0 ? unit(L + V) : Nc;
  return E * ggxLobe(std::clamp(glm::dot(Nc, H), 0.0, 1.0), NdotL, std::clamp(glm::dot(Nc, V), 0.0, 1.0), roughness * roughness) * NdotL;
}

// (H1)-(H3) the sheen's lobe, times E and N.L: Charlie's distribution and visibility, alpha_s
// the floored roughness squared.
glm::dvec3 sheenDirect(glm::dvec3 N, glm::dvec3 V, glm::dvec3 L, glm::dvec3 E, glm::dvec3 color, double roughness) {
  const double NdotL = std::clamp(glm::dot(N, L), 0.0, 1.0);
  if (NdotL <= 0) return glm::dvec3(0);
  const double NdotV = std::clamp(glm::dot(N, V), 0.0, 1.0);
  const glm::dvec3 H = glm::length(L + V) > 0 ? unit(L + V) : N;
  const double alpha = std::pow(std::max(roughness, 1e-3), 2);
  const double NdotH = std::clamp(glm::dot(N, H), 0.0, 1.0);
  const double D = (2 + 1 / alpha) * std::pow(1 - NdotH * NdotH, 1 / (2 * alpha)) / (2 * std::numbers::pi);
  auto lambda = [&](double c) {
    auto l = [&](double x) {
      const double t = (1 - alpha) * (1 - alpha);
      auto mix = [&](double a, double b) { return a + (b - a) * t; };
      return mix(21.5473, 25.3245) / (1 + mix(3.82987, 3.32435) * std::pow(x, mix(0.19823, 0.16801))) + mix(-1.97760, -1.27393) * x +
             mix(-4.32054, -4.85967);
    };
    return c < 0.5 ? std::exp(l(c)) : std::exp(2 * l(0.5) - l(1 - c));
  };
  const double den = (1 + lambda(NdotV) + lambda(NdotL)) * 4 * NdotV * NdotL;
  const double vis = den > 0 ? std::clamp(1 / den, 0.0, 1.0) : 0;
  return color * D * vis * E * NdotL;
}

// (I0) the map's direction for a world direction: turned back by the rotation about +Y.
glm::dvec3 environmentDirection(glm::dvec3 d, double rotation) {
  const double c = std::cos(rotation), s = std::sin(rotation);
  return {c * d.x - s * d.z, d.y, s * d.x + c * d.z};
}

// A texel-centred bilinear read at (x, y) in texels (x - 0.5, y - 0.5 from the corner), u wrapping and v clamped.
glm::dvec3 bilinear(const EquirectImage& image, glm::dvec2 uv) {
  const double x = uv.x * image.width - 0.5, y = std::clamp(uv.y * image.height - 0.5, 0.0, image.height - 1.0);
  const double x0 = std::floor(x), y0 = std::floor(y), fx = x - x0, fy = y - y0;
  auto texel = [&](double tx, double ty) {
    const int ix = ((int(tx) % image.width) + image.width) % image.width, iy = std::min(int(ty), image.height - 1);
    return glm::dvec3(image.at(ix, iy));
  };
  return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), fx), glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), fx), fy);
}

// P(R, roughness): the levels read at lod = roughness x (levels - 1), linearly between two.
glm::dvec3 prefiltered(const PrefilteredSpecular& specular, glm::dvec3 m, double roughness) {
  const double u = (m.x == 0 && m.z == 0) ? 0.5 : std::atan2(m.x, -m.z) / (2 * std::numbers::pi) + 0.5;
  const glm::dvec2 uv(u, std::acos(std::clamp(m.y, -1.0, 1.0)) / std::numbers::pi);
  const double lod = roughness * (specular.levels.size() - 1);
  const int lower = int(std::floor(lod)), upper = std::min(lower + 1, int(specular.levels.size()) - 1);
  return glm::mix(bilinear(specular.levels[lower], uv), bilinear(specular.levels[upper], uv), lod - lower);
}

// The BRDF table at (NdotV, roughness): (A, B) of the split sum and the sheen's E_s, bilinear,
// clamped to its texel centres.
glm::dvec3 brdfTable(const BrdfLut& lut, double NdotV, double roughness) {
  const double x = std::clamp(NdotV * lut.size - 0.5, 0.0, lut.size - 1.0), y = std::clamp(roughness * lut.size - 0.5, 0.0, lut.size - 1.0);
  const int x0 = int(x), y0 = int(y), x1 = std::min(x0 + 1, lut.size - 1), y1 = std::min(y0 + 1, lut.size - 1);
  auto at = [&](int tx, int ty) { return glm::dvec3(lut.texels[size_t(ty) * lut.size + tx]); };
  return glm::mix(glm::mix(at(x0, y0), at(x1, y0), x - x0), glm::mix(at(x0, y1), at(x1, y1), x - x0), y - y0);
}

// (I2) with (I3) the specular occlusion, before the intensity: a lobe of that roughness about N,
// reflected about `reflectionNormal` (N, or N4's bent normal).
glm::dvec3 environmentSpecular(glm::dvec3 N, glm::dvec3 reflectionNormal, glm::dvec3 V, double roughness, double occlusion,
                               const Reflectance& f, const ResolvedEnvironment& e, const EnvironmentInputs& in) {
  const double NdotV = std::clamp(glm::dot(N, V), 0.0, 1.0);
  const glm::dvec3 R = 2 * glm::dot(reflectionNormal, V) * reflectionNormal - V;
  const glm::dvec3 ab = brdfTable(in.lut, NdotV, roughness);
  const double alpha = roughness * roughness;
  const double so = std::clamp(std::pow(NdotV + occlusion, std::exp2(-16 * alpha - 1)) - 1 + occlusion, 0.0, 1.0);
  // (K3) f0 towards the film's: Schlick's form solved for the f0 that gives it at N.V.
  const double x5 = std::min(std::pow(1 - NdotV, 5), 0.9999);
  const glm::dvec3 f0 = glm::mix(f.f0, glm::clamp((f.film - x5) / (1 - x5), 0.0, 1.0), f.filmStrength);
  return prefiltered(in.lighting.specular, environmentDirection(R, e.rotation), roughness) * (f0 * ab.x + f.f90 * ab.y) * so;
}

// (I1) + (I2).
glm::dvec3 environmentTerm(const SurfaceInputs& s, glm::dvec3 N, glm::dvec3 V, glm::dvec3 cDiff, const Reflectance& f, const Anisotropy& a,
                           const ResolvedEnvironment& e, const EnvironmentInputs& in) {
  const glm::dvec3 diffuse = cDiff * reflectedIrradiance(in.lighting.irradiance, environmentDirection(N, e.rotation)) * s.occlusion;
  return e.intensity * (diffuse + environmentSpecular(N, bentNormal(N, V, a, s.roughness), V, s.roughness, s.occlusion, f, e, in));
}

}  // namespace

Radiance shade(const SurfaceInputs& s, const MaterialInputs& m, const ResolvedScene& scene, const EnvironmentInputs* environment,
               const std::vector<double>& visibility) {
  const Camera& cam = scene.camera;
  const glm::dvec3 N = unit(s.normal);
  const glm::dvec3 V = cam.projection == Projection::Orthographic ? -cam.forward : unit(cam.eye - s.position);
  const glm::dvec3 cDiff = s.baseColor * (1 - s.metallic);
  // A translucent medium's diffuse reflectance, in every term but T4 (shading.md, Inputs).
  const glm::dvec3 cReflected = m.translucent ? cDiff * m.diffuseScale : cDiff;
  const Reflectance f = reflectance(s, std::clamp(glm::dot(N, V), 0.0, 1.0));
  const double alpha = s.roughness * s.roughness;
  const Anisotropy anisotropy = anisotropyOf(s, N);
  Radiance r;
  r.emission = s.emission;
  r.ambient = cReflected * scene.ambient * s.occlusion;
  if (scene.environment) r.ambient += environmentTerm(s, N, V, cReflected, f, anisotropy, *scene.environment, *environment);
  glm::dvec3 coatDirect(0), sheenDirectSum(0);  // (C2), (H3): each light's, shadowed as its direct term
  const glm::dvec3 Nc = glm::length(s.clearcoatNormal) > 0 ? unit(s.clearcoatNormal) : N;
  for (size_t k = 0; k < scene.lights.size(); ++k) {
    const Light& light = scene.lights[k];
    glm::dvec3 L;
    const glm::dvec3 E = irradiance(light, s.position, scene.minLightDistance, L);
    // (S1) the light's visibility shadows its direct term; its translucency is light that went through.
    const double v = visibility.empty() ? 1.0 : visibility[k];
    r.direct += brdfDirect(N, V, L, E, cReflected, f, alpha, anisotropy) * v;
    coatDirect += clearcoatDirect(Nc, V, L, E, s.clearcoatRoughness) * v;
    sheenDirectSum += sheenDirect(N, V, L, E, s.sheenColor, s.sheenRoughness) * v;
    if (!m.translucent) continue;
    // (T5) what wrapping the diffuse term adds, unshadowed: the light the medium carries.
    const double NdotL = glm::dot(N, L);
    const glm::dvec3 wrapped = glm::max((NdotL + m.wrap) / (1.0 + m.wrap), glm::dvec3(0));
    r.direct += (cReflected / std::numbers::pi) * E * (wrapped - std::max(NdotL, 0.0));
    const glm::dvec3 vLT = L + N * m.distortion;
    const double x = std::clamp(glm::dot(V, -vLT), 0.0, 1.0);
    const double back = (m.power == 0 ? 1.0 : std::pow(x, m.power)) * m.scale * light.translucencyScale;
    r.translucency += (cDiff / std::numbers::pi) * E * (back + m.ambient) * s.thickness;
  }
  if (s.sheenColor != glm::dvec3(0)) {
    // (H5) the base under the sheen, everything but its emission; (H3), (H4) the sheen's own.
    const double NdotV = std::clamp(glm::dot(N, V), 0.0, 1.0);
    const double albedo = brdfTable(environment->lut, NdotV, s.sheenRoughness).z;
    const double baseScale = 1 - std::max({s.sheenColor.r, s.sheenColor.g, s.sheenColor.b}) * albedo;
    r.ambient *= baseScale;
    r.direct = r.direct * baseScale + sheenDirectSum;
    r.translucency *= baseScale;
    if (scene.environment)
      r.ambient += scene.environment->intensity * s.sheenColor *
                   prefiltered(environment->lighting.specular,
                               environmentDirection(2 * glm::dot(N, V) * N - V, scene.environment->rotation), s.sheenRoughness) *
                   albedo * s.occlusion;
  }
  if (s.clearcoat <= 0) return r;
  // (C1) the coat's cover, (C3) its environment, (C4) every other term under it.
  const double cover = s.clearcoat * (0.04 + 0.96 * std::pow(1 - std::clamp(glm::dot(Nc, V), 0.0, 1.0), 5));
  const Radiance under = r;
  r.emission = under.emission * (1 - cover);
  r.translucency = under.translucency * (1 - cover);
  r.direct = under.direct * (1 - cover) + cover * coatDirect;
  r.ambient = under.ambient * (1 - cover);
  if (scene.environment)
    r.ambient +=
        cover * scene.environment->intensity *
        environmentSpecular(Nc, Nc, V, s.clearcoatRoughness, s.occlusion, {glm::dvec3(1), glm::dvec3(1)}, *scene.environment, *environment);
  return r;
}

}  // namespace lucent::reference
