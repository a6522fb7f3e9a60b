#include "train/detector_dataset.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>

#include "core/common/json_view.h"

namespace cogddn::train {

namespace {

core::Result<FrameRecord> parse_frame(const core::Json& j) {
  FrameRecord f;
  f.image = j.at("image").get<std::string>();
  f.horizon_deg = j.at("pose").at("horizon_deg").get<double>();
  for (const core::Json& o : j.at("objects")) {
    const auto& b = o.at("box");
    const auto& c = o.at("center_m");
    const auto& s = o.at("size_m");
    core::ObjectTarget t;
    t.category = o.at("category_index").get<int>();
    t.box = {b[0].get<int>(), b[1].get<int>(), b[2].get<int>(), b[3].get<int>()};
    t.pixels = o.at("pixels").get<long>();
    t.box3d.center = {c[0].get<double>(), c[1].get<double>(), c[2].get<double>()};
    t.box3d.size = {s[0].get<double>(), s[1].get<double>(), s[2].get<double>()};
    t.box3d.yaw_deg = o.at("yaw_deg").get<double>();
    core::Detection d;
    d.category = o.at("category").get<std::string>();
    d.box = t.box;
    d.pixels = t.pixels;
    d.box3d = t.box3d;
    d.distance_m = o.at("distance_m").get<double>();
    d.bearing_deg = o.at("bearing_deg").get<double>();
    f.objects.push_back(t);
    f.truth.push_back(std::move(d));
  }
  for (const core::Json& v : j.at("free_floor_m")) f.free_floor_m.push_back(v.get<float>());
  return f;
}

}  // namespace

core::Result<DetectorDataset> load_detector_dataset(const std::string& dir,
                                                    const std::string& split, int max_frames) {
  auto manifest = core::read_json_file(dir + "/dataset.json");
  if (!manifest) return manifest.error();
  DetectorDataset data;
  data.dir = dir;
  try {
    if (manifest->value("format", "") != "cogddn-perception-dataset")
      return core::Error{dir + "/dataset.json", "not a cogddn perception dataset"};
    data.image_px = manifest->at("image_px").get<int>();
    data.fov_deg = manifest->at("fov_deg").get<double>();
  } catch (const std::exception& e) {
    return core::Error{dir + "/dataset.json", e.what()};
  }

  const std::string labels_path = dir + "/labels.jsonl";
  std::ifstream in(labels_path);
  if (!in) return core::Error{labels_path, "cannot open"};
  std::vector<FrameRecord> all;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    auto j = core::parse_json_text(line, labels_path + ": line " + std::to_string(line_no));
    if (!j) return j.error();
    try {
      if (j->at("split").get<std::string>() != split) continue;
      for (const core::Json& o : j->at("objects")) {
        const int index = o.at("category_index").get<int>();
        if (index >= int(data.categories.size())) data.categories.resize(size_t(index) + 1);
        data.categories[size_t(index)] = o.at("category").get<std::string>();
      }
      auto frame = parse_frame(*j);
      if (!frame) return frame.error();
      all.push_back(std::move(frame).value());
    } catch (const std::exception& e) {
      return core::Error{labels_path + ": line " + std::to_string(line_no), e.what()};
    }
  }
  if (all.empty()) return core::Error{labels_path, "no frames in split \"" + split + "\""};
  if (max_frames > 0 && size_t(max_frames) < all.size()) {
    const double step = double(all.size()) / max_frames;
    for (int i = 0; i < max_frames; ++i) data.frames.push_back(all[size_t(i * step)]);
  } else {
    data.frames = std::move(all);
  }

  const int n = int(data.frames.size()), px = data.image_px;
  data.images = torch::empty({n, px, px, 3}, torch::kUInt8);
  for (int i = 0; i < n; ++i) {
    const std::string path = dir + "/" + data.frames[size_t(i)].image;
    cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
    if (bgr.empty()) return core::Error{path, "cannot read the image"};
    if (bgr.cols != px || bgr.rows != px)
      return core::Error{path, "is " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                                   ", the manifest says " + std::to_string(px)};
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    std::memcpy(data.images[i].data_ptr<uint8_t>(), rgb.data, size_t(px) * px * 3);
  }
  return data;
}

Batch make_batch(const DetectorDataset& data, const core::DetectorNetSpec& net,
                 const std::vector<size_t>& indices, const std::vector<bool>& mirror) {
  const int b = int(indices.size()), g = net.grid(), px = data.image_px;
  std::vector<int64_t> index_list(indices.begin(), indices.end());
  torch::Tensor images = data.images.index_select(0, torch::tensor(index_list));
  std::vector<torch::Tensor> heat, reg, mask, free;
  Batch out;
  for (int i = 0; i < b; ++i) {
    const FrameRecord& f = data.frames[indices[size_t(i)]];
    std::vector<core::ObjectTarget> objects = f.objects;
    std::vector<float> free_m = f.free_floor_m;
    if (mirror[size_t(i)]) {
      images[i] = images[i].flip({1});
      for (core::ObjectTarget& o : objects) {
        o.box = {px - o.box.x1, o.box.y0, px - o.box.x0, o.box.y1};
        o.box3d.center.x = -o.box3d.center.x;
        o.box3d.yaw_deg = -o.box3d.yaw_deg;
      }
      std::reverse(free_m.begin(), free_m.end());
    }
    core::NetCamera camera{px, data.fov_deg, f.horizon_deg};
    core::HeadTargets t = core::encode_targets(net, camera, objects, free_m);
    out.objects += t.objects;
    auto wrap = [](std::vector<float>& v, std::vector<int64_t> shape) {
      return torch::from_blob(v.data(), shape, torch::kFloat32).clone();
    };
    heat.push_back(wrap(t.heatmap, {net.classes, g, g}));
    reg.push_back(wrap(t.regression, {core::kRegressionChannels, g, g}));
    mask.push_back(wrap(t.mask, {1, g, g}));
    free.push_back(wrap(t.free, {core::kFreeBins}));
  }
  out.images = images.permute({0, 3, 1, 2}).to(torch::kFloat32).div_(255.0f).contiguous();
  out.heatmap = torch::stack(heat);
  out.regression = torch::stack(reg);
  out.mask = torch::stack(mask);
  out.free = torch::stack(free);
  return out;
}

}  // namespace cogddn::train
