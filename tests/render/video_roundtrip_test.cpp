// VideoEncoder round trip: encode synthetic frames, decode the MP4 with libavformat/libavcodec
// and compare codec, size, frame count and pixels; plus the error and killed-run paths.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "render/video_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

namespace {

using overtop::render::Frame;
using overtop::render::VideoEncoder;
using overtop::render::VideoOptions;

constexpr int kWidth = 64;
constexpr int kHeight = 48;
constexpr double kFps = 25.0;

std::filesystem::path output_path(const std::string& name) {
  const std::filesystem::path dir = OVERTOP_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::filesystem::remove(path);
  return path;
}

// A smooth gradient that moves right with t: easy on chroma subsampling, but different per frame.
Frame gradient_frame(int t) {
  Frame f;
  f.width = kWidth;
  f.height = kHeight;
  f.rgba.resize(static_cast<std::size_t>(kWidth) * kHeight * 4);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      std::uint8_t* p = &f.rgba[(static_cast<std::size_t>(y) * kWidth + x) * 4];
      p[0] = static_cast<std::uint8_t>(std::min(255, 3 * x + 4 * t));
      p[1] = static_cast<std::uint8_t>(40 + 4 * y);
      p[2] = static_cast<std::uint8_t>(230 - 2 * (x + y));
      p[3] = 255;
    }
  return f;
}

struct DecodedVideo {
  std::string codec;
  int width = 0;
  int height = 0;
  int frames = 0;
  std::vector<std::uint8_t> rgba_at;  // RGBA of the frame asked for, converted back
};

// Decodes every frame of `path`; keeps frame `keep` as RGBA (BT.709 limited range, as written).
DecodedVideo decode(const std::filesystem::path& path, int keep = -1) {
  DecodedVideo out;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0)
    throw std::runtime_error("cannot open " + path.string());
  avformat_find_stream_info(fmt, nullptr);
  const AVCodec* decoder = nullptr;
  const int index = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (index < 0 || !decoder) {
    avformat_close_input(&fmt);
    throw std::runtime_error("no video stream in " + path.string());
  }
  AVCodecContext* dec = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(dec, fmt->streams[index]->codecpar);
  avcodec_open2(dec, decoder, nullptr);
  out.codec = avcodec_get_name(fmt->streams[index]->codecpar->codec_id);
  out.width = fmt->streams[index]->codecpar->width;
  out.height = fmt->streams[index]->codecpar->height;

  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto drain = [&] {
    while (avcodec_receive_frame(dec, frame) == 0) {
      if (out.frames == keep) {
        SwsContext* sws = sws_getContext(frame->width, frame->height,
                                         static_cast<AVPixelFormat>(frame->format), frame->width,
                                         frame->height, AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr,
                                         nullptr, nullptr);
        const int* c709 = sws_getCoefficients(SWS_CS_ITU709);
        sws_setColorspaceDetails(sws, c709, 0, c709, 1, 0, 1 << 16, 1 << 16);
        out.rgba_at.resize(static_cast<std::size_t>(frame->width) * frame->height * 4);
        std::uint8_t* dst[1] = {out.rgba_at.data()};
        const int dst_stride[1] = {frame->width * 4};
        sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, dst_stride);
        sws_freeContext(sws);
      }
      ++out.frames;
      av_frame_unref(frame);
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == index && avcodec_send_packet(dec, pkt) >= 0) drain();
    av_packet_unref(pkt);
  }
  avcodec_send_packet(dec, nullptr);
  drain();
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&dec);
  avformat_close_input(&fmt);
  return out;
}

double mean_abs_rgb_diff(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                         int channel) {
  double sum = 0.0;
  const std::size_t n = a.size() / 4;
  for (std::size_t i = 0; i < n; ++i) sum += std::abs(int(a[i * 4 + channel]) - int(b[i * 4 + channel]));
  return sum / static_cast<double>(n);
}

TEST(VideoRoundTrip, DecodesH264WithSizeCountAndPixels) {
  const auto path = output_path("roundtrip.mp4");
  constexpr int kFrames = 25;
  constexpr int kCheckedFrame = 12;  // mid-GOP, so a predicted (not key) frame is checked
  {
    VideoEncoder encoder(path.string(), kWidth, kHeight, kFps);
    EXPECT_EQ(encoder.codec_name(), "libx264");
    EXPECT_EQ(encoder.warning(), "");
    for (int t = 0; t < kFrames; ++t) encoder.push(gradient_frame(t));
    encoder.finish();
    encoder.finish();  // idempotent
    EXPECT_EQ(encoder.frames_written(), kFrames);
  }
  const DecodedVideo video = decode(path, kCheckedFrame);
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.width, kWidth);
  EXPECT_EQ(video.height, kHeight);
  EXPECT_EQ(video.frames, kFrames);
  ASSERT_EQ(video.rgba_at.size(), gradient_frame(0).rgba.size());
  // Tolerance set before the first run: yuv420p at CRF 20 on a smooth gradient costs a few
  // levels per channel (chroma subsampling + 8-bit limited-range rounding + quantisation);
  // 6 of 255 mean absolute difference is well below what a wrong frame or colour matrix gives.
  const Frame source = gradient_frame(kCheckedFrame);
  for (int ch = 0; ch < 3; ++ch)
    EXPECT_LE(mean_abs_rgb_diff(video.rgba_at, source.rgba, ch), 6.0) << "channel " << ch;
}

TEST(VideoRoundTrip, UnopenablePathThrowsWithPath) {
  const std::string path = "/nonexistent-dir/x.mp4";
  try {
    VideoEncoder encoder(path, kWidth, kHeight, kFps);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open video file '" + path + "'"),
              std::string::npos)
        << e.what();
  }
}

TEST(VideoRoundTrip, RejectsOddSizeAndMismatchedFrames) {
  const auto path = output_path("odd.mp4");
  EXPECT_THROW(VideoEncoder(path.string(), 63, 48, kFps), std::runtime_error);
  VideoEncoder encoder(output_path("mismatch.mp4").string(), kWidth, kHeight, kFps);
  Frame wrong = gradient_frame(0);
  wrong.width = 32;
  EXPECT_THROW(encoder.push(wrong), std::runtime_error);
}

TEST(VideoRoundTrip, DestroyedWithoutFinishStillDecodes) {
  const auto path = output_path("no_finish.mp4");
  constexpr int kFrames = 10;
  {
    VideoEncoder encoder(path.string(), kWidth, kHeight, kFps);
    for (int t = 0; t < kFrames; ++t) encoder.push(gradient_frame(t));
  }  // the destructor drains and writes the trailer
  const DecodedVideo video = decode(path);
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.frames, kFrames);
}

// A killed run never reaches the destructor; fragmented MP4 must keep the frames written so far.
TEST(VideoRoundTrip, KilledRunFileStillDecodes) {
  const auto path = output_path("killed.mp4");
  constexpr int kFrames = 60;  // keyframes at 0, 25, 50 (gop = fps)
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      VideoEncoder encoder(path.string(), kWidth, kHeight, kFps);
      for (int t = 0; t < kFrames; ++t) encoder.push(gradient_frame(t % 40));
      raise(SIGKILL);
    } catch (...) {
    }
    _exit(1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child failed before it could be killed";
  const DecodedVideo video = decode(path);
  EXPECT_EQ(video.codec, "h264");
  // Set before the first run: the fragment holding the first GOP (25 frames) is written when the
  // second keyframe reaches the muxer; later frames may still sit in x264's lookahead.
  EXPECT_GE(video.frames, 25);
  EXPECT_LE(video.frames, kFrames);
}

TEST(VideoRoundTrip, FallsBackToMpeg4WhenEncoderMissing) {
  const auto path = output_path("fallback.mp4");
  constexpr int kFrames = 8;
  VideoOptions options;
  options.encoder = "no-such-encoder";
  {
    VideoEncoder encoder(path.string(), kWidth, kHeight, kFps, options);
    EXPECT_EQ(encoder.codec_name(), "mpeg4");
    EXPECT_NE(encoder.warning().find("no-such-encoder"), std::string::npos) << encoder.warning();
    for (int t = 0; t < kFrames; ++t) encoder.push(gradient_frame(t));
    encoder.finish();
  }
  const DecodedVideo video = decode(path, 3);
  EXPECT_EQ(video.codec, "mpeg4");
  EXPECT_EQ(video.frames, kFrames);
  // Same tolerance as the H.264 test (set beforehand): q=3 MPEG-4 is of similar fidelity.
  const Frame source = gradient_frame(3);
  for (int ch = 0; ch < 3; ++ch)
    EXPECT_LE(mean_abs_rgb_diff(video.rgba_at, source.rgba, ch), 6.0) << "channel " << ch;
}

}  // namespace
