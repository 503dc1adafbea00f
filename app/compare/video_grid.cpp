#include "app/compare/video_grid.h"

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "app/run/run_case.h"
#include "render/video_encoder.h"
#include "render/video_reader.h"

namespace overtop::app {

render::RenderSpec compare_render_spec(const ComparePlan& plan) {
  const CompareMember* widest = &plan.members.front();
  for (const CompareMember& m : plan.members)
    if (solver::resolved_surface_viscosity(m.preset.spec) > solver::resolved_surface_viscosity(widest->preset.spec))
      widest = &m;
  render::RenderSpec spec = resolve_render_spec(widest->preset);
  spec.width = plan.base.output.width;
  spec.height = plan.base.output.height;
  return spec;
}

std::optional<render::FrameGrid> compare_grid(const ComparePlan& plan) {
  const solver::Box& d = plan.base.spec.domain;
  const double aspect = (d.max.x() - d.min.x()) / (d.max.y() - d.min.y());
  return render::frame_grid(plan.members.size(), plan.base.output.width, plan.base.output.height, aspect);
}

std::string no_grid_note(const ComparePlan& plan) {
  return fmt::format("no compare.mp4: {} members do not fit a {}x{} frame at {}x{} px or more each; each "
                     "member's CSVs and summary are in runs/",
                     plan.members.size(), plan.base.output.width, plan.base.output.height, render::kMinTileWidth,
                     render::kMinTileHeight);
}

int tile_member_videos(const std::vector<std::filesystem::path>& folders, const std::string& video_name,
                       const render::FrameGrid& grid, int width, int height, double fps,
                       const std::filesystem::path& path) {
  std::vector<std::unique_ptr<render::VideoReader>> readers;
  for (const auto& folder : folders) {
    const std::filesystem::path file = folder / video_name;
    readers.push_back(std::filesystem::exists(file) ? std::make_unique<render::VideoReader>(file.string()) : nullptr);
  }
  std::vector<render::Frame> last(folders.size());
  render::VideoEncoder encoder(path.string(), width, height, fps);
  render::Frame frame;
  int frames = 0;
  while (true) {
    bool any = false;
    for (std::size_t k = 0; k < readers.size(); ++k)
      if (readers[k] && readers[k]->next(last[k])) any = true;
    if (!any) break;
    frame.resize(width, height);
    std::fill(frame.rgba.begin(), frame.rgba.end(), std::uint8_t{255});
    for (std::size_t k = 0; k < last.size(); ++k)
      if (!last[k].rgba.empty()) render::place_tile(grid, k, last[k], frame);
    encoder.push(frame);
    ++frames;
  }
  encoder.finish();
  return frames;
}

}  // namespace overtop::app
