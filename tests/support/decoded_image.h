#pragma once
// An image or video frame decoded to RGB24 by the ffmpeg command-line tool, so that e2e tests
// read PNGs and MP4s the way a user's player would, not through the code that wrote them.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace overtop::test {

struct Rgb {
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;
  const unsigned char* at(int x, int y) const { return &pixels[(static_cast<std::size_t>(y) * width + x) * 3]; }
};

/// Frame `frame` of `file` (a PNG is frame 0), which must be `width` × `height`; empty when
/// ffmpeg fails or the size differs.
inline Rgb decode(const std::filesystem::path& file, int width, int height, int frame = 0) {
  Rgb image;
  const std::string cmd = "ffmpeg -v error -i '" + file.string() + "' -vf 'select=eq(n\\," + std::to_string(frame) +
                          ")' -frames:v 1 -f rawvideo -pix_fmt rgb24 -";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return image;
  image.pixels.resize(static_cast<std::size_t>(width) * height * 3);
  const std::size_t got = fread(image.pixels.data(), 1, image.pixels.size(), pipe);
  pclose(pipe);
  if (got != image.pixels.size()) return Rgb{};
  image.width = width;
  image.height = height;
  return image;
}

// Frames in an MP4, read by ffprobe (a separate program: the run itself never shells out).
inline int ffprobe_frames(const std::filesystem::path& mp4, std::string* codec = nullptr) {
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=codec_name,nb_read_frames -of csv=p=0 '" + mp4.string() + "'";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return -1;
  char buf[256] = {0};
  const bool got = fgets(buf, sizeof buf, pipe) != nullptr;
  pclose(pipe);
  if (!got) return -1;
  std::string line(buf);
  const auto comma = line.find(',');
  if (comma == std::string::npos) return -1;
  if (codec) *codec = line.substr(0, comma);
  return std::stoi(line.substr(comma + 1));
}

}  // namespace overtop::test
