#include "core/common/image.h"

#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace cogddn::core {

namespace {
// OpenCV stores colour as BGR(A); the project's images are RGB(A).
cv::Mat to_mat(const Image& image) {
  const int type = image.channels == 1 ? CV_8UC1 : image.channels == 3 ? CV_8UC3 : CV_8UC4;
  cv::Mat m(image.height, image.width, type, const_cast<uint8_t*>(image.pixels.data()));
  cv::Mat out;
  if (image.channels == 3)
    cv::cvtColor(m, out, cv::COLOR_RGB2BGR);
  else if (image.channels == 4)
    cv::cvtColor(m, out, cv::COLOR_RGBA2BGRA);
  else
    out = m.clone();
  return out;
}

Image from_mat(const cv::Mat& m) {
  cv::Mat rgb;
  if (m.channels() == 3)
    cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);
  else if (m.channels() == 4)
    cv::cvtColor(m, rgb, cv::COLOR_BGRA2RGBA);
  else
    rgb = m;
  Image img(rgb.cols, rgb.rows, rgb.channels());
  for (int y = 0; y < rgb.rows; ++y)
    std::copy_n(rgb.ptr<uint8_t>(y), size_t(rgb.cols) * rgb.channels(), img.at(0, y));
  return img;
}
}  // namespace

std::vector<uint8_t> encode_png(const Image& image) {
  std::vector<uint8_t> out;
  if (image.empty()) return out;
  cv::imencode(".png", to_mat(image), out, {cv::IMWRITE_PNG_COMPRESSION, 3});
  return out;
}

Result<Image> decode_png(const std::vector<uint8_t>& bytes, const std::string& source) {
  if (bytes.empty()) return Error{source, "empty image data"};
  cv::Mat m = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  if (m.empty() || m.depth() != CV_8U) return Error{source, "not an 8-bit PNG image"};
  return from_mat(m);
}

Status write_png(const Image& image, const std::string& path) {
  const auto bytes = encode_png(image);
  if (bytes.empty()) return Error{path, "cannot encode an empty image"};
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  if (!out) return Error{path, "cannot write file"};
  return Ok{};
}

Result<Image> read_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open file"};
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  return decode_png(bytes, path);
}

}  // namespace cogddn::core
