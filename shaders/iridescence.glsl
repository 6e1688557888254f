// KHR_materials_iridescence, as docs/shading.md (K0)-(K3) state it: a thin film over the
// material whose interference colours its specular reflection, the Fresnel of Belcour and
// Barla (2017, "A Practical Extension to Microfacet Theory for the Modeling of Varying
// Iridescence") as the glTF Sample Viewer evaluates it: once a pixel, at N.V. Needs brdf.glsl.

// The CIE XYZ sensitivity to an optical path difference `opd` (nm) with phase `shift`, as the
// Fourier transforms of Belcour and Barla's Gaussian fit, in linear Rec. 709.
vec3 filmSensitivity(float opd, vec3 shift) {
  float phase = 2.0 * PI * opd * 1.0e-9;
  const vec3 val = vec3(5.4856e-13, 4.4201e-13, 5.2481e-13);
  const vec3 pos = vec3(1.6810e+06, 1.7953e+06, 2.2084e+06);
  const vec3 var = vec3(4.3278e+09, 9.3046e+09, 6.6121e+09);
  vec3 xyz = val * sqrt(2.0 * PI * var) * cos(pos * phase + shift) * exp(-phase * phase * var);
  xyz.x += 9.7470e-14 * sqrt(2.0 * PI * 4.5282e+09) * cos(2.2399e+06 * phase + shift.x) * exp(-4.5282e+09 * phase * phase);
  xyz /= 1.0685e-7;
  const mat3 xyzToRec709 = mat3(3.2404542, -0.9692660, 0.0556434, -1.5371385, 1.8760108, -0.2040259, -0.4985314, 0.0415560, 1.0572252);
  return xyzToRec709 * xyz;
}

float schlick(float f0, float cosTheta) {
  float x = 1.0 - cosTheta;
  float x2 = x * x;
  return f0 + (1.0 - f0) * (x2 * x2 * x);
}

// (K1) F_irid: the reflectance of air, a film of index `filmIor` and `thickness` nm, and a base
// of reflectance f0 (F2's), at cos(theta_1) = N.V.
vec3 thinFilmFresnel(float cosTheta1, float filmIor, float thickness, vec3 f0) {
  float n2 = mix(1.0, filmIor, smoothstep(0.0, 0.03, thickness));  // no film: no interface
  float sin2Theta2 = (1.0 - cosTheta1 * cosTheta1) / (n2 * n2);
  if (sin2Theta2 >= 1.0) return vec3(1.0);  // total internal reflection
  float cosTheta2 = sqrt(1.0 - sin2Theta2);
  float r12 = schlick(((n2 - 1.0) / (n2 + 1.0)) * ((n2 - 1.0) / (n2 + 1.0)), cosTheta1);
  float t121 = 1.0 - r12;
  float phi21 = n2 < 1.0 ? 0.0 : PI;  // pi - phi12
  vec3 sqrtF0 = sqrt(clamp(f0, 0.0, 0.9999));
  vec3 n3 = (1.0 + sqrtF0) / (1.0 - sqrtF0);
  vec3 r23f0 = ((n3 - n2) / (n3 + n2)) * ((n3 - n2) / (n3 + n2));
  float x = 1.0 - cosTheta2;
  vec3 r23 = r23f0 + (1.0 - r23f0) * (x * x * x * x * x);
  vec3 phi = vec3(phi21) + mix(vec3(0.0), vec3(PI), lessThan(n3, vec3(n2)));
  float opd = 2.0 * n2 * thickness * cosTheta2;
  vec3 r123 = clamp(r12 * r23, 1e-5, 0.9999);
  vec3 rs = t121 * t121 * r23 / (1.0 - r123);
  vec3 reflectance = r12 + rs;
  vec3 cm = rs - t121;
  for (int m = 1; m <= 2; ++m) {
    cm *= sqrt(r123);
    reflectance += cm * 2.0 * filmSensitivity(float(m) * opd, float(m) * phi);
  }
  return clamp(reflectance, 0.0, 1.0);  // a reflectance: the fit's Rec. 709 can leave [0, 1]
}
