// MissionServer's Render step: screenshots on the simulated clock, frames for viewers (DDS,
// the web UI, Foxglove) on the wall clock, and Foxglove's 3D scene.
#include <chrono>
#include <cstdio>
#include <utility>
#include <vector>

#include "mission_server.h"
#include "swima/render/jpeg_codec.h"
#include "swima/render/png_codec.h"

namespace swima::server {

void MissionServer::Render(double t_s) {
  if (views_.foxglove) views_.foxglove->PublishScene(cfg_.m, st_.display, t_s);
  if (!views_.renderer) return;
  const bool shot = t_s + 1e-9 >= st_.next_shot_s;
  const bool live = !cfg_.opt.lockstep &&
                    SteadyClock::now() - st_.last_frame_wall > std::chrono::milliseconds(200);
  if (!shot && !live) return;
  const render::Image& img = RenderScene(t_s);
  if (shot && !cfg_.opt.out_dir.empty()) {
    char name[64];
    std::snprintf(name, sizeof name, "/screenshots/t%07.1f.png", t_s);
    render::WritePng(cfg_.opt.out_dir + name, img);
    ++st_.screenshots;
    st_.next_shot_s += cfg_.m.outputs.screenshot_every_s;
  }
  PublishFrame(img, t_s);
  if (views_.ui) {
    const auto jpeg =
        render::JpegAvailable() ? render::EncodeJpeg(img, 75) : std::vector<uint8_t>{};
    if (!jpeg.empty()) views_.ui->PublishFrame(jpeg, t_s);
  }
  st_.last_frame_wall = SteadyClock::now();
}

const render::Image& MissionServer::RenderScene(double t_s) {
  std::vector<render::PlannedPath> paths;
  for (const auto& ap : survey_.plan().agents) {
    render::PlannedPath pp;
    pp.agent_id = ap.agent_id;
    for (const auto& q : ap.path) pp.points.push_back({q.x_m, q.y_m});
    paths.push_back(std::move(pp));
  }
  std::vector<geom::Segment> lanes;
  for (const auto& l : survey_.plan().lanes) lanes.push_back({l.a, l.b});
  return views_.renderer->Render(
      BuildScene(cfg_.m, st_.display, t_s, cfg_.m.name, std::move(paths), std::move(lanes)));
}

void MissionServer::PublishFrame(const render::Image& img, double t_s) {
  std::vector<uint8_t> jpeg =
      render::JpegAvailable() ? render::EncodeJpeg(img, 80) : render::EncodePng(img);
  dds::Frame f{};
  f.seq = ++st_.frame_seq;
  f.time_s = t_s;
  f.width = static_cast<uint32_t>(img.width_px);
  f.height = static_cast<uint32_t>(img.height_px);
  std::string enc = render::JpegAvailable() ? "jpeg" : "png";
  f.encoding = enc.data();
  f.data = dds::BorrowOctets(jpeg);
  views_.frame_writer.Write(f);
  if (views_.foxglove) views_.foxglove->PublishImage(jpeg, enc, t_s);
}

}  // namespace swima::server
