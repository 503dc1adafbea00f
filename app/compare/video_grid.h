#pragma once
// compare.mp4 for many members: each member drawn alone into a tile of a grid. Members advanced
// in lockstep are tiled by the render thread as they go (FrameJob::grid); members spread over
// MPI ranks each write their own video at the tile size, and rank 0 tiles those afterwards.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/compare/plan.h"
#include "render/frame_grid.h"
#include "render/render_spec.h"

namespace overtop::app {

/// One colour range for all members (DESIGN §3): the preset's own, or the physical-scale default
/// of the member with the largest ν_S, so that a viscosity field is not clipped in any tile.
render::RenderSpec compare_render_spec(const ComparePlan& plan);

/// Members drawn side by side in one frame, at most; beyond, a grid of tiles.
inline constexpr std::size_t kMaxSideBySide = 8;

/// The grid of the plan's members in the base preset's frame, or none when the tiles would be
/// too small to read (then there is no compare.mp4; the note says why).
std::optional<render::FrameGrid> compare_grid(const ComparePlan& plan);
std::string no_grid_note(const ComparePlan& plan);

/// Reads each member's `video_name` in `folders` and writes their frames tiled into `path`,
/// frame by frame (a member whose video ended early keeps its last frame). Returns the frames
/// written. Throws std::runtime_error naming the file that cannot be read or written.
int tile_member_videos(const std::vector<std::filesystem::path>& folders, const std::string& video_name,
                       const render::FrameGrid& grid, int width, int height, double fps,
                       const std::filesystem::path& path);

}  // namespace overtop::app
