// params.glsl -- every constant, code and struct the shaders receive, defined
// once. It is GLSL 330 core AND C++17 with GLM (see geometry.glsl for the rules
// of the shared source): the passes declare std140 uniform blocks of the structs
// below (uniforms.glsl), and the library compiles the same declarations as C++
// (atmosphere/src/shader_types.h), fills them, and uploads them byte for byte.
//
// So that the C++ layout IS the std140 layout, every struct here is made of
// rows of 16 bytes: four 4-byte scalars (float, int; never bool, whose size
// differs), or one vec4, or a struct that is itself such rows, or a mat4 (four
// vec4 columns). std140 aligns vec4, mat4 and structs to 16 bytes and packs
// scalars at 4; C++ packs all of them at 4; on rows of 16 the two agree. The
// renderer checks sizeof against GL_UNIFORM_BLOCK_DATA_SIZE when it links a
// pass, and tests/test_gpu_uniform_layout.cpp checks every member's offset.
#ifndef ATMOSPHERE_PARAMS_GLSL
#define ATMOSPHERE_PARAMS_GLSL

// GLSL's parameter qualifiers, which C++ spells as references (glsl_cpp.h).
#ifndef ATMOSPHERE_CPP
#define IN(x) const in x
#define OUT(x) out x
#define INOUT(x) inout x
#endif

const float kPi = 3.14159265358979f;

// DensityProfile::type.
const int kDensityExponential = 0;  // exp(-h / scale_height)
const int kDensityTent = 1;         // max(0, 1 - |h - center| / half_width)
const int kDensityConstant = 2;     // 1

// AtmosphereParameters::mie_phase_model.
const int kPhaseHenyeyGreenstein = 0;
const int kPhaseCornetteShanks = 1;

// FogParameters::mode and ::distance (atmosphere/fog.h).
const int kFogNone = 0;
const int kFogLinear = 1;
const int kFogExp = 2;
const int kFogExp2 = 3;
const int kFogMedium = 4;
const int kFogEyePlane = 0;
const int kFogRadial = 1;

// ViewParameters::camera_model: the camera models of atmosphere/camera.h, and an
// engine's view and projection matrices (atmosphere/scene_view.h).
const int kCameraPerspective = 0;
const int kCameraFisheye = 1;
const int kCameraEquirect = 2;
const int kCameraMatrices = 3;
const int kCameraCubemap = 4;

// ViewParameters::output.
const int kOutputLinear = 0;          // linear sRGB, cd m^-2
const int kOutputToneMappedSrgb = 1;  // 1 - exp(-exposure x), then the sRGB curve
const int kOutputViewDirection = 2;   // the unit view direction, for tests

// ViewParameters::scene_depth: what the composite's scene texture holds.
const int kSceneDepthStandard = 0;  // window depth d in [0, 1], NDC z = 2 d - 1; far: d = 1
const int kSceneDepthReversed = 1;  // glClipControl(..., GL_ZERO_TO_ONE): NDC z = d; far: d = 0
const int kSceneDistance = 2;       // metres along the view ray; the sky: not finite or <= 0

// Wavelengths come in bands of four (one vec4 lane each): at most 16 bands (64
// wavelengths).
const int kMaxBands = 16;

// The relative number density of a medium against altitude (kDensity*).
struct DensityProfile {
  int type;
  float scale_height;  // m, > 0 (exponential)
  float center;        // m (tent)
  float half_width;    // m, > 0 (tent)
};

// What does not depend on wavelength.
struct AtmosphereParameters {
  float bottom_radius;       // planet radius, m
  float top_radius;          // top of the atmosphere, m (> bottom_radius)
  float mie_g;               // asymmetry parameter, |g| < 1
  float sun_angular_radius;  // rad
  DensityProfile rayleigh_density;
  DensityProfile mie_density;
  DensityProfile ozone_density;
  int mie_phase_model;  // kPhase*
  // The transmittance table's size in texels (for the half-texel mapping).
  int transmittance_width;
  int transmittance_height;
  int band_count;  // bands in use, [1, kMaxBands]
  // The multiple-scattering table's size in texels (multiple_scattering.glsl).
  int multiple_scattering_width;
  int multiple_scattering_height;
  int unused0;
  int unused1;
};

// The fog (atmosphere/fog.h), wavelength-independent part; its spectra are in
// AtmosphereBand.
struct FogParameters {
  int mode;              // kFog*
  int distance;          // GL modes: kFogEyePlane or kFogRadial
  float start;           // kFogLinear: m
  float end;             // kFogLinear: m (!= start)
  float density;         // kFogExp, kFogExp2: m^-1
  float g;               // kFogMedium: Henyey-Greenstein asymmetry parameter
  float start_distance;  // kFogMedium: no fog closer along the view ray, m
  // kFogMedium: the fog's column density along a view ray (m) where it ends
  // (fog_cutoff_column_m; a huge number for "never").
  float cutoff_column;
  // kFogMedium: its largest extinction over the wavelengths, m^-1 (fog.h).
  float max_extinction;
  float unused0;
  float unused1;
  float unused2;
  DensityProfile profile;  // kFogMedium: kDensityConstant or kDensityExponential
  vec4 colour;             // GL modes: linear sRGB, cd m^-2 (w unused)
};

// One band of up to four wavelengths. Coefficients at density 1 (m^-1), zero for
// an absent medium and in unused lanes.
struct AtmosphereBand {
  vec4 rayleigh_scattering;  // extinction = scattering (no absorption)
  vec4 mie_scattering;
  vec4 mie_extinction;        // scattering + absorption
  vec4 ozone_absorption;      // extinction = absorption (no scattering)
  vec4 solar_irradiance;      // W m^-2 nm^-1
  vec4 ground_albedo;         // [0, 1]
  vec4 fog_extinction;        // the fog medium
  vec4 fog_scattering;        // albedo x extinction
  vec4 fog_ambient_radiance;  // W m^-2 sr^-1 nm^-1
};

// How one band's lanes become linear sRGB: the radiance weights (CIE XYZ weights
// times the XYZ -> sRGB matrix, cd m^-2 per W m^-2 sr^-1 nm^-1) and the
// transmittance weights (colour.h's transmittance_to_linear_srgb_weights).
struct BandColour {
  vec4 radiance_to_red;
  vec4 radiance_to_green;
  vec4 radiance_to_blue;
  vec4 transmittance_to_red;
  vec4 transmittance_to_green;
  vec4 transmittance_to_blue;
};

// The atmosphere's uniform block: rebuilt when the atmosphere, its fog or the
// wavelengths change.
struct AtmosphereUniforms {
  AtmosphereParameters atmosphere;
  FogParameters fog;
  AtmosphereBand bands[kMaxBands];
  BandColour colours[kMaxBands];
};

// One draw's view: the camera, the sun, the quadrature and the output.
struct ViewParameters {
  mat4 clip_to_view;   // kCameraMatrices: the inverse projection matrix
  mat4 view_to_world;  // kCameraMatrices: the inverse view matrix (world units)
  // xyz: the camera relative to the planet's centre, m, in the frame of the view
  // directions; w: its altitude above the ground, m (exact, not |xyz| - radius).
  vec4 camera;
  vec4 sun_direction;  // xyz: unit, toward the sun, in the same frame
  // xyz: the unit forward axis of the camera (the depth axis of the eye-plane
  // fog distance); right and up complete the angle-based perspective frame.
  vec4 forward;
  vec4 right;
  vec4 up;
  vec4 viewport;  // x, y, width, height of the target viewport, pixels
  vec4 image;     // the camera image's width and height (pixels), tan(fov / 2), yaw (rad)
  // The sky pass with the sky-view table (sky_view.glsl), for the table's
  // camera altitude and sun: x the horizon's zenith angle (rad), y and z the
  // zenith cosines of the sun disk's lower and upper edge; and the disk's
  // radiance across it, ln L = c0 + c1 x + c2 x^2 per linear sRGB channel (L in
  // cd m^-2, x in [-1, 1] from the lower edge to the upper).
  vec4 sky_view_frame;
  vec4 sun_disk_c0;
  vec4 sun_disk_c1;
  vec4 sun_disk_c2;
  // The aerial-perspective volume (aerial_volume.glsl): x its slices, y the
  // first slice's distance and z the last's (m); w unused.
  vec4 aerial_volume;
  int camera_model;       // kCamera*
  int scene_depth;        // kSceneDepth* / kSceneDistance (the composite)
  int view_samples;       // quadrature intervals along each view ray
  int shadow_samples;     // intervals along each marched shadow ray
  int shadow_march;       // 1: march the shadow rays (for comparison), 0: the table
  int sun_disk;           // 1: draw the sun disk
  int ground;             // 1: draw the ground
  int output_mode;        // kOutput*
  float exposure;         // kOutputToneMappedSrgb: cd^-1 m^2
  float metres_per_unit;  // kCameraMatrices: metres per world unit
  float near_depth;       // kCameraMatrices: NDC z of the near plane (-1, or 1 reversed)
  float far_depth;        // NDC z of the far plane (1, or 0 reversed), where the sky is drawn
  // The composite: 1 marches the atmosphere (and a fog medium) to each scene
  // point; 0 leaves T = 1, S = 0, so that only a GL fog mode acts.
  int aerial_perspective;
  // The sky-view table's size in texels (sky_view.glsl).
  int sky_view_width;
  int sky_view_height;
  int aerial_volume_slice;  // the slice a build pass of the volume renders
  // 1: light scattered more than once, from the multiple-scattering table
  // (multiple_scattering.glsl); 0: single scattering only.
  int multiple_scattering;
  int unused0;
  int unused1;
  int unused2;
};

// The two blocks, u_atmosphere (AtmosphereUniforms) and u_view (ViewParameters),
// reach the shared functions differently in the two languages, with the same
// names in the function bodies. In GLSL they are the uniform blocks themselves
// (uniforms.glsl), read where they are: Mesa copies a struct argument at every
// call (passing the 4 KiB atmosphere block by value cost the sky pass 5% on
// llvmpipe, measured with bench_sky_pass, single-threaded CPU time; a bigger
// driver-dependent risk than gain). In C++ they are parameters. A function that reads both declares
// ATMOSPHERE_UNIFORMS_PARAMS first in its parameter list and is called with
// ATMOSPHERE_UNIFORMS_ARGS; one that reads only the view, ATMOSPHERE_VIEW_PARAMS and
// ATMOSPHERE_VIEW_ARGS.
#ifdef ATMOSPHERE_CPP
// (A function may read only one of the two: [[maybe_unused]].)
#define ATMOSPHERE_UNIFORMS_PARAMS                         \
  [[maybe_unused]] const AtmosphereUniforms &u_atmosphere, \
      [[maybe_unused]] const ViewParameters &u_view,
#define ATMOSPHERE_UNIFORMS_ARGS u_atmosphere, u_view,
#define ATMOSPHERE_VIEW_PARAMS const ViewParameters &u_view,
#define ATMOSPHERE_VIEW_ARGS u_view,
#else
#define ATMOSPHERE_UNIFORMS_PARAMS
#define ATMOSPHERE_UNIFORMS_ARGS
#define ATMOSPHERE_VIEW_PARAMS
#define ATMOSPHERE_VIEW_ARGS
#endif

#endif  // ATMOSPHERE_PARAMS_GLSL
