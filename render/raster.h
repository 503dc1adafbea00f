#pragma once
// CPU rasterisation of anti-aliased discs and lines into a Frame. Particles are splatted here
// rather than drawn as GL point sprites: llvmpipe spends about 1 µs per sprite or instanced
// quad, this costs a few ns per covered pixel (figures in particle_layer.h).
#include "render/colormap.h"
#include "render/frame.h"
#include "render/view_transform.h"

namespace overtop::render {

/// Fill the pixels of `rect` (clipped to the frame) with `colour`.
void fill_rect(Frame& canvas, const Viewport& rect, Rgba8 colour);
/// Blend a disc of `radius` px centred at (cx, cy) px, clipped to `clip`; edge pixels get
/// their covered fraction (1 px ramp).
void splat_disc(Frame& canvas, const Viewport& clip, float cx, float cy, float radius, Rgba8 colour);
/// Blend a line segment of `width` px from (x0, y0) to (x1, y1), clipped to `clip`.
void draw_segment(Frame& canvas, const Viewport& clip, float x0, float y0, float x1, float y1,
                  float width, Rgba8 colour);

/// Blend a square of side `side` px centred at (cx, cy), its sides along the unit pixel
/// direction (ux, uy) and across it: square ends, so a row of them ends flush (wall tiles).
void fill_square(Frame& canvas, const Viewport& clip, float cx, float cy, float side, float ux, float uy,
                 Rgba8 colour);

}  // namespace overtop::render
