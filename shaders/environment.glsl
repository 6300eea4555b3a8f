// The environment probe's light (scene/environment.h): irradiance E(n) from nine SH
// coefficients with Ramamoorthi & Hanrahan's constants (2001, eq. 13; the CPU's twin is
// scene/spherical_harmonics.cpp), as tone: intensity x max(luminance(E), 0) / pi. E rings below
// zero opposite a small bright source, hence the clamp. Compiled in only for scenes with an
// [environment] (ENVIRONMENT 1).
// L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22 (linear RGB, world axes).
uniform highp vec3 u_environment_sh[9];
uniform float u_environment_scale;  // intensity / pi

float environment_light(vec3 n) {
  const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
  highp vec3 e = c1 * u_environment_sh[8] * (n.x * n.x - n.y * n.y) +
                 c3 * u_environment_sh[6] * n.z * n.z + c4 * u_environment_sh[0] -
                 c5 * u_environment_sh[6] +
                 2.0 * c1 * (u_environment_sh[4] * n.x * n.y + u_environment_sh[7] * n.x * n.z +
                             u_environment_sh[5] * n.y * n.z) +
                 2.0 * c2 * (u_environment_sh[3] * n.x + u_environment_sh[1] * n.y +
                             u_environment_sh[2] * n.z);
  return max(dot(e, vec3(0.2126, 0.7152, 0.0722)), 0.0) * u_environment_scale;
}
