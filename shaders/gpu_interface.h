// The interface between the renderer's C++ (renderer/gpu) and its shaders, named once: the
// limits, the enums the passes share, and the descriptor bindings of every pass. Both
// languages include this file: C++ gets `inline constexpr int`s in lucent::gpu, GLSL
// `const int`s, under the same names, so a binding is found by one name in either language.
// The structs the passes share are in scene_data.glsl and renderer/gpu/gpu_types.h.
#ifndef LUCENT_GPU_INTERFACE_H
#define LUCENT_GPU_INTERFACE_H

#ifdef __cplusplus
namespace lucent::gpu {
#define GPU_CONSTANT(name, value) inline constexpr int name = value
#else
#define GPU_CONSTANT(name, value) const int name = value
#endif

// ---- Limits
GPU_CONSTANT(MAX_LIGHTS, 64);        // scene.md "lights"; the lighting pass's LIGHT_COUNT is 0..64
GPU_CONSTANT(AOV_COUNT, 9);          // scene.md "aovs"
GPU_CONSTANT(SLOT_COUNT, 17);        // textures a material reads
GPU_CONSTANT(MAX_SHADOW_VIEWS, 24);  // shadow maps of a frame (a point light inside the model's bounds takes 6)
GPU_CONSTANT(WORKGROUP_SIZE, 8);     // compute passes: 8x8 (16x16 costs llvmpipe's lighting ~20 % more)

// ---- A material's texture slots (MaterialData.slots, the G-buffer pass's slotTextures)
GPU_CONSTANT(SLOT_BASE_COLOR, 0);
GPU_CONSTANT(SLOT_METALLIC_ROUGHNESS, 1);
GPU_CONSTANT(SLOT_NORMAL, 2);
GPU_CONSTANT(SLOT_OCCLUSION, 3);
GPU_CONSTANT(SLOT_EMISSIVE, 4);
GPU_CONSTANT(SLOT_THICKNESS, 5);
GPU_CONSTANT(SLOT_TRANSMISSION, 6);
GPU_CONSTANT(SLOT_SPECULAR, 7);                // KHR_materials_specular's specularTexture (its alpha)
GPU_CONSTANT(SLOT_SPECULAR_COLOR, 8);          // and its specularColorTexture (sRGB)
GPU_CONSTANT(SLOT_CLEARCOAT, 9);               // KHR_materials_clearcoat's clearcoatTexture (r)
GPU_CONSTANT(SLOT_CLEARCOAT_ROUGHNESS, 10);    // its clearcoatRoughnessTexture (g)
GPU_CONSTANT(SLOT_CLEARCOAT_NORMAL, 11);       // its clearcoatNormalTexture
GPU_CONSTANT(SLOT_SHEEN_COLOR, 12);            // KHR_materials_sheen's sheenColorTexture (sRGB)
GPU_CONSTANT(SLOT_SHEEN_ROUGHNESS, 13);        // its sheenRoughnessTexture (a)
GPU_CONSTANT(SLOT_IRIDESCENCE, 14);            // KHR_materials_iridescence's iridescenceTexture (r)
GPU_CONSTANT(SLOT_IRIDESCENCE_THICKNESS, 15);  // its iridescenceThicknessTexture (g)
GPU_CONSTANT(SLOT_ANISOTROPY, 16);             // KHR_materials_anisotropy's anisotropyTexture (rg direction, b strength)

// ---- The G-buffer's layers: targets past gb0-gb3 that a frame has only where a surface it
// draws needs one (FrameShape::layers, bit GBUFFER_LAYER_* set). A frame's layers take the
// targets after gb3 in this order, as many as it has (layerTarget, frame_targets.h; the
// *_TARGET specialisation constants of gbuffer.frag and lighting.comp): lavapipe has eight
// colour attachments, so a frame holds four layers at most, and one whose surfaces need all
// five leaves out the last, anisotropy (drawn isotropic; shading.md N0).
GPU_CONSTANT(GBUFFER_LAYER_SPECULAR, 0);     // the dielectric's f0, f90 (shading.md F1)
GPU_CONSTANT(GBUFFER_LAYER_CLEARCOAT, 1);    // the clear coat's strength, roughness, normal (C0)
GPU_CONSTANT(GBUFFER_LAYER_SHEEN, 2);        // the sheen's colour and roughness (H0)
GPU_CONSTANT(GBUFFER_LAYER_IRIDESCENCE, 3);  // the thin film's Fresnel at N.V and its strength (K0, K1)
GPU_CONSTANT(GBUFFER_LAYER_ANISOTROPY, 4);   // the anisotropy's strength and direction (N0)
GPU_CONSTANT(GBUFFER_LAYER_TARGETS, 4);      // the targets a frame's layers can take

// ---- Where a material's local thickness t comes from (MaterialData.thicknessMode; shading.md T3)
GPU_CONSTANT(THICKNESS_NONE, 0);  // not translucent
GPU_CONSTANT(THICKNESS_CONSTANT, 1);
GPU_CONSTANT(THICKNESS_TEXTURE, 2);
GPU_CONSTANT(THICKNESS_VERTEX, 3);
GPU_CONSTANT(THICKNESS_VOLUME, 4);  // KHR_materials_volume, Beer-Lambert

// ---- Punctual light types (LightData.positionAndType.w)
GPU_CONSTANT(LIGHT_DIRECTIONAL, 0);
GPU_CONSTANT(LIGHT_POINT, 1);
GPU_CONSTANT(LIGHT_SPOT, 2);

// ---- How a shadow map is read (the passes' SHADOW_FILTER constant; scene.md "shadows.filter")
GPU_CONSTANT(SHADOW_FILTER_NONE, 0);      // no light casts: no shadow map is read
GPU_CONSTANT(SHADOW_FILTER_BILINEAR, 1);  // one bilinear depth comparison
GPU_CONSTANT(SHADOW_FILTER_PCF, 2);       // nine on a 3x3 grid one texel apart

// ---- Tone maps (the passes' TONEMAP constant): scene.md "tonemap" in its order, and linear
GPU_CONSTANT(TONEMAP_PBR_NEUTRAL, 0);
GPU_CONSTANT(TONEMAP_ACES, 1);
GPU_CONSTANT(TONEMAP_CLAMP, 2);   // "none": clamp to [0, 1]
GPU_CONSTANT(TONEMAP_LINEAR, 3);  // exr: scene-linear, no tone map

// ---- How far towards the output pixel the lighting pass goes (its OUTPUT constant)
GPU_CONSTANT(OUTPUT_RADIANCE, 0);  // scene-linear radiance and coverage: the SSAA resolve follows
GPU_CONSTANT(OUTPUT_DISPLAY, 1);   // premultiplied display-referred colour: FXAA follows
GPU_CONSTANT(OUTPUT_FINAL, 2);     // the output pixel

// ---- AOV layers (the lighting pass's aovOut), in scene.md's order
GPU_CONSTANT(AOV_ALBEDO, 0);
GPU_CONSTANT(AOV_NORMAL, 1);
GPU_CONSTANT(AOV_POSITION, 2);
GPU_CONSTANT(AOV_DEPTH, 3);
GPU_CONSTANT(AOV_THICKNESS, 4);
GPU_CONSTANT(AOV_TRANSLUCENCY, 5);
GPU_CONSTANT(AOV_DIRECT, 6);
GPU_CONSTANT(AOV_AMBIENT, 7);
GPU_CONSTANT(AOV_EMISSION, 8);
GPU_CONSTANT(LAYER_BEAUTY, -1);  // the image's layer (scene.md output.layer): beauty, else an AOV_*

// ---- Descriptor bindings
// Set 0 of the G-buffer and lighting passes: what every pass of a frame reads.
GPU_CONSTANT(BINDING_FRAME, 0);      // uniform Frame (FrameData)
GPU_CONSTANT(BINDING_MATERIALS, 1);  // buffer Materials (MaterialData[])
// Set 1 of the G-buffer pass: the drawn material's textures, SLOT_COUNT of them.
GPU_CONSTANT(MATERIAL_SET, 1);
GPU_CONSTANT(BINDING_SLOT_TEXTURES, 0);
// The rest of the lighting pass's set 0 (the forward pass's has the lights, environment and shadows too).
GPU_CONSTANT(BINDING_LIGHTS, 3);           // buffer Lights (LightData[])
GPU_CONSTANT(BINDING_DEPTH, 4);            // the G-buffer's depth, sampled
GPU_CONSTANT(BINDING_GBUFFER, 5);          // gb0..gb3 as storage images: 5, 6, 7, 8
GPU_CONSTANT(BINDING_GBUFFER_LAYERS, 16);  // the layer targets, GBUFFER_LAYER_TARGETS storage images (gb0, unread, for one the frame lacks)
GPU_CONSTANT(BINDING_LIT, 9);              // what the lighting pass writes (OUTPUT_*)
GPU_CONSTANT(BINDING_AOVS, 10);            // AOV_COUNT storage images
GPU_CONSTANT(BINDING_COUNTERS, 11);        // buffer Counters
GPU_CONSTANT(BINDING_ENVIRONMENT, 14);     // the environment's prefiltered specular levels (shading.md I2)
GPU_CONSTANT(BINDING_BRDF_LUT, 15);        // the split-sum table (A, B)
GPU_CONSTANT(BINDING_SHADOW_MAPS, 12);     // the frame's shadow maps, one layer a view, with depth comparison
GPU_CONSTANT(BINDING_SHADOW_VIEWS, 13);    // buffer ShadowViews (ShadowView[]): where each layer looks
// The post passes (SSAA resolve, FXAA), set 0.
GPU_CONSTANT(BINDING_POST_FILTERED, 0);  // the input, bilinear (FXAA only)
GPU_CONSTANT(BINDING_POST_OUTPUT, 1);    // the output pixel
GPU_CONSTANT(BINDING_POST_INPUT, 2);     // the input, loaded

#ifdef __cplusplus
}  // namespace lucent::gpu
#endif
#undef GPU_CONSTANT

#endif  // LUCENT_GPU_INTERFACE_H
