/* render_shaders.c - the GLSL programs: lit meshes, procedural ground (with and without the
 * shadow map), sky, shadow depth.
 *
 * Shading is linear-light Lambert + Blinn-Phong with a Schlick Fresnel term, a sun (irradiance
 * about 3 in scene units) and a hemispherical sky/ground ambient, in linear light; each fragment
 * shader encodes its own output to sRGB (encode()). Shadows: one hardware-filtered tap of a
 * depth texture (sampler2DShadow with GL_LINEAR = 2x2 PCF). Ground lines are analytic and
 * antialiased with fwidth, since MSAA does not smooth what a fragment shader draws. On llvmpipe
 * every per-fragment operation is paid for every shaded 4x4 block, so transcendental functions are
 * kept out of the fragment shaders where a cheaper form gives the same picture. */
#include <stdio.h>

#include "render_shaders.h"

#define GLSL_HEADER "#version 330 core\n"

/* Linear light to sRGB, per pixel: the framebuffer is plain RGBA8 (render_draw.c says why). A
 * degree-6 polynomial in c^(1/4), exact at 0 and 1, within 0.76 of a byte of the sRGB curve
 * everywhere (never a byte off by more than 1): two square roots and six multiply-adds instead of
 * pow's log2 and exp2, which cost llvmpipe about a fifth of the frame. */
#define ENCODE                                                                                     \
    "vec4 encode(vec3 c) {\n"                                                                      \
    "  vec3 t = sqrt(sqrt(clamp(c, 0.0, 1.0)));\n"                                                 \
    "  vec3 p = t * -6.75298670 + 20.6004884;\n"                                                   \
    "  p = p * t - 23.0104160;\n"                                                                  \
    "  p = p * t + 10.8070546;\n"                                                                  \
    "  p = p * t - 0.603809537;\n"                                                                 \
    "  p = p * t - 0.0403308291;\n"                                                                \
    "  return vec4(clamp(p * t, 0.0, 1.0), 1.0);\n"                                                \
    "}\n"

/* distance fog, per vertex for the meshes (their triangles are small) */
#define FOG_VS                                                                                     \
    "uniform vec3 uEye;\n"                                                                         \
    "float fogFactor(vec3 world) {\n"                                                              \
    "  return exp(-max(length(world - uEye) - 40.0, 0.0) * 0.006);\n"                              \
    "}\n"

/* fragment side: sun, sky/ground ambient, the shadow map, fog colour */
#define LIGHTING                                                                                   \
    "uniform vec3 uEye;\n"                                                                         \
    "uniform vec3 uSunDir;\n"                                                                      \
    "uniform vec3 uSunColor;\n"                                                                    \
    "uniform vec3 uSkyAmb;\n"                                                                      \
    "uniform vec3 uGroundAmb;\n"                                                                   \
    "uniform vec3 uFogColor;\n"                                                                    \
    "uniform sampler2DShadow uShadow;\n"                                                           \
    "uniform int uShadowOn;\n"                                                                     \
    "uniform float uShadowBias;\n" ENCODE "float sunVisible(vec4 lp) {\n"                          \
    "  if (uShadowOn == 0) return 1.0;\n"                                                          \
    "  vec3 p = lp.xyz / lp.w * 0.5 + 0.5;\n"                                                      \
    "  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;\n"      \
    "  return texture(uShadow, vec3(p.xy, p.z - uShadowBias));\n"                                  \
    "}\n"

static const char *const lit_vs = GLSL_HEADER FOG_VS "layout(location = 0) in vec3 aPos;\n"
                                                     "layout(location = 1) in vec3 aNormal;\n"
                                                     "layout(location = 2) in vec3 aColor;\n"
                                                     "uniform mat4 uModel;\n"
                                                     "uniform mat3 uNormalMat;\n"
                                                     "uniform mat4 uVP;\n"
                                                     "uniform mat4 uLightVP;\n"
                                                     "out vec3 vWorld;\n"
                                                     "out vec3 vNormal;\n"
                                                     "out vec3 vColor;\n"
                                                     "out vec4 vLight;\n"
                                                     "out float vFog;\n"
                                                     "void main() {\n"
                                                     "  vec4 w = uModel * vec4(aPos, 1.0);\n"
                                                     "  vWorld = w.xyz;\n"
                                                     "  vNormal = uNormalMat * aNormal;\n"
                                                     "  vColor = aColor;\n"
                                                     "  vLight = uLightVP * w;\n"
                                                     "  vFog = fogFactor(w.xyz);\n"
                                                     "  gl_Position = uVP * w;\n"
                                                     "}\n";

/* the path ribbon: each vertex is a centreline point (aPos) with the path's unit normal in the
 * road plane and the side, +1 or -1 (aNormal = nx, ny, side). The strip is widened by three
 * pixels' worth at each vertex (uPixWorld: a pixel's world size per metre of distance) so that
 * the fragment shader can antialias the ribbon's edges analytically, like the ground's lines
 * (vS: the signed distance across the ribbon): the renderer multisamples only the vehicle's
 * rectangles (render_draw.c) */
static const char *const path_vs = GLSL_HEADER FOG_VS
    "layout(location = 0) in vec3 aPos;\n"
    "layout(location = 1) in vec3 aNormal;\n"
    "layout(location = 2) in vec3 aColor;\n"
    "uniform mat4 uVP;\n"
    "uniform mat4 uLightVP;\n"
    "uniform float uHalfWidth;\n"
    "uniform float uPixWorld;\n"
    "out vec3 vWorld;\n"
    "out vec3 vNormal;\n"
    "out vec3 vColor;\n"
    "out vec4 vLight;\n"
    "out float vFog;\n"
    "out float vS;\n"
    "void main() {\n"
    "  float s = aNormal.z * (uHalfWidth + 3.0 * uPixWorld * length(aPos - uEye));\n"
    "  vec3 w = aPos + vec3(aNormal.xy * s, 0.0);\n"
    "  vWorld = w;\n"
    "  vNormal = vec3(0.0, 0.0, 1.0);\n"
    "  vColor = aColor;\n"
    "  vLight = uLightVP * vec4(w, 1.0);\n"
    "  vFog = fogFactor(w);\n"
    "  vS = s;\n"
    "  gl_Position = uVP * vec4(w, 1.0);\n"
    "}\n";

/* powers by multiplication: x^5 (Schlick) and x^80 (the highlight). With RR_PATH (the path
 * ribbon, blended) the alpha is the pixel's coverage of the ribbon: a box filter one pixel wide
 * across it (fwidth of vS), exactly 1.0 inside */
#define LIT_FS                                                                                     \
    LIGHTING                                                                                       \
    "in vec3 vWorld;\n"                                                                            \
    "in vec3 vNormal;\n"                                                                           \
    "in vec3 vColor;\n"                                                                            \
    "in vec4 vLight;\n"                                                                            \
    "in float vFog;\n"                                                                             \
    "#ifdef RR_PATH\n"                                                                             \
    "in float vS;\n"                                                                               \
    "uniform float uHalfWidth;\n"                                                                  \
    "#endif\n"                                                                                     \
    "uniform vec3 uTint;\n"                                                                        \
    "uniform float uTintAmount;\n"                                                                 \
    "uniform vec3 uEmissive;\n"                                                                    \
    "uniform float uGloss;\n"                                                                      \
    "out vec4 oColor;\n"                                                                           \
    "void main() {\n"                                                                              \
    "  vec3 n = normalize(vNormal);\n"                                                             \
    "  vec3 v = normalize(uEye - vWorld);\n"                                                       \
    "  if (dot(n, v) < 0.0) n = -n;\n" /* two-sided: meshes that cannot be culled, mirrored        \
                                          wheels */                                                \
    "  vec3 albedo = mix(vColor, uTint, uTintAmount);\n"                                           \
    "  float ndl = max(dot(n, uSunDir), 0.0);\n"                                                   \
    "  float vis = ndl > 0.0 ? sunVisible(vLight) : 0.0;\n"                                        \
    "  vec3 amb = mix(uGroundAmb, uSkyAmb, 0.5 + 0.5 * n.z);\n"                                    \
    "  vec3 h = normalize(uSunDir + v);\n"                                                         \
    "  float k = 1.0 - max(dot(h, v), 0.0), k2 = k * k;\n"                                         \
    "  float fres = 0.04 + 0.96 * (k2 * k2 * k);\n"                                                \
    "  float x = max(dot(n, h), 0.0), x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8;\n"    \
    "  float x64 = x16 * x16;\n"                                                                   \
    "  x64 *= x64;\n"                                                                              \
    "  float spec = uGloss * fres * (x64 * x16) * 8.0;\n"                                          \
    "  vec3 c = albedo * (uSunColor * ndl * vis + amb) + uSunColor * spec * ndl * vis;\n"          \
    "  c += uEmissive;\n"                                                                          \
    "  oColor = encode(mix(uFogColor, c, vFog));\n"                                                \
    "#ifdef RR_PATH\n"                                                                             \
    "  float fw = max(fwidth(vS), 1e-6), d = abs(vS);\n"                                           \
    "  oColor.a = clamp((min(d + 0.5 * fw, uHalfWidth) - max(d - 0.5 * fw, -uHalfWidth)) / fw,\n"  \
    "                   0.0, 1.0);\n"                                                              \
    "#endif\n"                                                                                     \
    "}\n"

static const char *const lit_fs = GLSL_HEADER LIT_FS;
static const char *const path_fs = GLSL_HEADER "#define RR_PATH 1\n" LIT_FS;

/* the ground: a quad in the xy plane about uOrigin. Its fog is per fragment (groundFog): over
 * hundreds of metres, interpolating it between vertices would be a few bytes off */
static const char *const ground_vs = GLSL_HEADER "layout(location = 0) in vec3 aPos;\n"
                                                 "uniform vec3 uOrigin;\n"
                                                 "uniform mat4 uVP;\n"
                                                 "uniform mat4 uLightVP;\n"
                                                 "out vec3 vWorld;\n"
                                                 "out vec4 vLight;\n"
                                                 "void main() {\n"
                                                 "  vec3 w = aPos + uOrigin;\n"
                                                 "  vWorld = w;\n"
                                                 "  vLight = uLightVP * vec4(w, 1.0);\n"
                                                 "  gl_Position = uVP * vec4(w, 1.0);\n"
                                                 "}\n";

/* asphalt pad: 1 m and 5 m grid (speed and yaw), lane markings along world x. Compiled twice:
 * with RR_SHADOWED for the patch under the vehicle that the shadow map covers, without it (no
 * texture lookups) for the rest of the road */
#define GROUND_FS                                                                                  \
    LIGHTING                                                                                       \
    "in vec3 vWorld;\n"                                                                            \
    "in vec4 vLight;\n"                                                                            \
    "out vec4 oColor;\n"                                                                           \
    "float groundFog(float d) {\n" /* exp(-x) as (e^(-x/16))^16, 3-term series: within 3e-5 */     \
    "  float y = max(d - 40.0, 0.0) * (0.006 / 16.0);\n"                                           \
    "  float e = 1.0 - y * (1.0 - y * (0.5 - y * (1.0 / 6.0)));\n"                                 \
    "  e *= e;\n"                                                                                  \
    "  e *= e;\n"                                                                                  \
    "  e *= e;\n"                                                                                  \
    "  return e * e;\n"                                                                            \
    "}\n"                                                                                          \
    "float line(float coord, float fw, float period, float width) {\n"                             \
    "  float d = abs(fract(coord / period + 0.5) - 0.5) * period;\n"                               \
    "  float cov = clamp((0.5 * width + 0.5 * fw - d) / fw, 0.0, 1.0);\n"                          \
    "  return cov * clamp(width / fw, 0.0, 1.0);\n" /* fade lines thinner than a pixel */          \
    "}\n"                                                                                          \
    "float band(float coord, float fw, float centre, float width) {\n"                             \
    "  float d = abs(coord - centre);\n"                                                           \
    "  return clamp((0.5 * width + 0.5 * fw - d) / fw, 0.0, 1.0);\n"                               \
    "}\n"                                                                                          \
    "void main() {\n"                                                                              \
    "  vec2 p = vWorld.xy;\n"                                                                      \
    "  vec2 fw = max(fwidth(p), vec2(1e-4));\n"                                                    \
    "  vec3 albedo = vec3(0.050, 0.051, 0.055);\n"                                                 \
    "  vec2 cell = floor(p * 0.5);\n"                                                              \
    "  float h = fract(sin(dot(cell, vec2(12.9898, 78.233))) * 43758.5453);\n"                     \
    "  albedo *= 0.9 + 0.2 * h;\n"                                                                 \
    "  float g1 = max(line(p.x, fw.x, 1.0, 0.02), line(p.y, fw.y, 1.0, 0.02));\n"                  \
    "  float g5 = max(line(p.x, fw.x, 5.0, 0.06), line(p.y, fw.y, 5.0, 0.06));\n"                  \
    "  albedo = mix(albedo, vec3(0.10), 0.6 * g1);\n"                                              \
    "  albedo = mix(albedo, vec3(0.20), 0.8 * g5);\n"                                              \
    "  float dash = step(fract(p.x / 12.0), 0.25);\n"                                              \
    "  float ay = abs(p.y);\n" /* the markings are symmetric about y = 0 */                        \
    "  float lane = max(band(ay, fw.y, 5.25, 0.15), dash * band(ay, fw.y, 1.75, 0.12));\n"         \
    "  albedo = mix(albedo, vec3(0.65, 0.65, 0.62), lane);\n"                                      \
    "  float ndl = max(uSunDir.z, 0.0);\n"                                                         \
    "#ifdef RR_SHADOWED\n"                                                                         \
    "  ndl *= sunVisible(vLight);\n"                                                               \
    "#endif\n"                                                                                     \
    "  vec3 c = albedo * (uSunColor * ndl + uSkyAmb);\n"                                           \
    "  oColor = encode(mix(uFogColor, c, groundFog(length(vWorld - uEye))));\n"                    \
    "}\n"

static const char *const ground_fs = GLSL_HEADER GROUND_FS;
static const char *const ground_shadow_fs = GLSL_HEADER "#define RR_SHADOWED 1\n" GROUND_FS;

static const char *const sky_vs = GLSL_HEADER
    "out vec2 vNdc;\n"
    "void main() {\n"
    "  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;\n"
    "  vNdc = p;\n"
    "  gl_Position = vec4(p, 1.0, 1.0);\n"
    "}\n";

/* the sun terms by repeated squaring: s^12 and s^600 ~ s^512 s^64 s^16 s^8 */
static const char *const sky_fs =
    GLSL_HEADER "in vec2 vNdc;\n"
                "uniform mat4 uInvVP;\n"
                "uniform vec3 uEye;\n"
                "uniform vec3 uSunDir;\n"
                "uniform vec3 uFogColor;\n"
                "out vec4 oColor;\n" ENCODE "void main() {\n"
                "  vec4 w = uInvVP * vec4(vNdc, 1.0, 1.0);\n"
                "  vec3 d = normalize(w.xyz / w.w - uEye);\n"
                "  float e = max(d.z, 0.0);\n"
                "  vec3 zenith = vec3(0.10, 0.24, 0.62);\n"
                "  vec3 c = mix(uFogColor, zenith, pow(e, 0.55));\n"
                "  float s = max(dot(d, uSunDir), 0.0), s2 = s * s, s4 = s2 * s2, s8 = s4 * s4;\n"
                "  float s16 = s8 * s8, s64 = s16 * s16;\n"
                "  s64 *= s64;\n"
                "  float s512 = s64 * s64;\n"
                "  s512 *= s512;\n"
                "  s512 *= s512;\n"
                "  float s600 = s512 * s64 * s16 * s8;\n"
                "  c += vec3(1.0, 0.9, 0.7) * (s600 * 6.0 + s8 * s4 * 0.12);\n"
                "  oColor = encode(c);\n"
                "}\n";

static const char *const shadow_vs =
    GLSL_HEADER "layout(location = 0) in vec3 aPos;\n"
                "uniform mat4 uModel;\n"
                "uniform mat4 uLightVP;\n"
                "void main() { gl_Position = uLightVP * uModel * vec4(aPos, 1.0); }\n";

static const char *const shadow_fs = GLSL_HEADER "void main() {}\n";

static GLuint compile(GLenum type, const char *src, char *log, size_t n) {
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        glGetShaderInfoLog(s, (GLsizei)n, NULL, log);
        glDeleteShader(s);
        return 0;
    }
    return s;
}

GLuint rr_shader_program(int k, char *log, size_t n) {
    static const char *const src[RR_PROG_COUNT][2] = {
        {lit_vs, lit_fs}, {ground_vs, ground_fs}, {ground_vs, ground_shadow_fs},
        {sky_vs, sky_fs}, {shadow_vs, shadow_fs}, {path_vs, path_fs}};
    if (n)
        log[0] = '\0';
    GLuint vs = compile(GL_VERTEX_SHADER, src[k][0], log, n);
    if (!vs)
        return 0;
    GLuint fs = compile(GL_FRAGMENT_SHADER, src[k][1], log, n);
    if (!fs) {
        glDeleteShader(vs);
        return 0;
    }
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        glGetProgramInfoLog(p, (GLsizei)n, NULL, log);
        glDeleteProgram(p);
        return 0;
    }
    return p;
}
