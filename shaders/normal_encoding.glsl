// Octahedral unit-vector encoding (Cigolle et al. 2014, "A Survey of Efficient
// Representations for Independent Unit Vectors"): two 16-bit channels, error < 2e-5 rad.

vec2 signNotZero(vec2 v) { return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }

// [0,1]^2 for a UNORM target. A zero vector encodes as +Z's neighbour; callers pass unit vectors.
vec2 encodeNormal(vec3 n) {
  n /= max(abs(n.x) + abs(n.y) + abs(n.z), 1e-30);
  vec2 e = n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * signNotZero(n.xy);
  return e * 0.5 + 0.5;
}

vec3 decodeNormal(vec2 e) {
  e = e * 2.0 - 1.0;
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  float t = max(-n.z, 0.0);
  n.xy += vec2(n.x >= 0.0 ? -t : t, n.y >= 0.0 ? -t : t);
  return normalize(n);
}
