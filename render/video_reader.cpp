#include "render/video_reader.h"

#include <stdexcept>
#include <utility>

#include "render/libav_handles.h"

namespace overtop::render {
namespace {

using libav::CodecContextDeleter;
using libav::FrameDeleter;
using libav::PacketDeleter;
using libav::SwsDeleter;

struct InputDeleter {
  void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};

}  // namespace

struct VideoReader::Impl {
  std::string path;
  std::unique_ptr<AVFormatContext, InputDeleter> format;
  std::unique_ptr<AVCodecContext, CodecContextDeleter> codec;
  std::unique_ptr<AVFrame, FrameDeleter> frame{av_frame_alloc()};
  std::unique_ptr<AVPacket, PacketDeleter> packet{av_packet_alloc()};
  std::unique_ptr<SwsContext, SwsDeleter> sws;
  int stream = -1;
  bool draining = false;  // the file is read to its end; the decoder is giving back what it holds

  [[noreturn]] void fail(const std::string& what, int code) const {
    throw std::runtime_error("cannot read video '" + path + "': " + what + ": " + libav::error_text(code));
  }

  // One decoded frame into `frame`; false at the end of the stream.
  bool decode_one() {
    while (true) {
      const int got = avcodec_receive_frame(codec.get(), frame.get());
      if (got == 0) return true;
      if (got == AVERROR_EOF) return false;
      if (got != AVERROR(EAGAIN)) fail("decoding", got);
      if (draining) return false;
      const int read = av_read_frame(format.get(), packet.get());
      if (read < 0) {  // end of file, or a file cut short: give back what the decoder holds
        draining = true;
        avcodec_send_packet(codec.get(), nullptr);
        continue;
      }
      if (packet->stream_index == stream) {
        const int sent = avcodec_send_packet(codec.get(), packet.get());
        if (sent < 0 && sent != AVERROR_INVALIDDATA) {
          av_packet_unref(packet.get());
          fail("decoding", sent);
        }
      }
      av_packet_unref(packet.get());
    }
  }
};

VideoReader::VideoReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  if (!m.frame || !m.packet) throw std::runtime_error("cannot read video '" + path + "': out of memory");
  AVFormatContext* raw = nullptr;
  int err = avformat_open_input(&raw, path.c_str(), nullptr, nullptr);
  if (err < 0) m.fail("opening", err);
  m.format.reset(raw);
  if ((err = avformat_find_stream_info(raw, nullptr)) < 0) m.fail("reading its streams", err);
  const AVCodec* decoder = nullptr;
  m.stream = av_find_best_stream(raw, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (m.stream < 0) m.fail("finding a video stream", m.stream);
  m.codec.reset(avcodec_alloc_context3(decoder));
  if (!m.codec) throw std::runtime_error("cannot read video '" + path + "': out of memory");
  if ((err = avcodec_parameters_to_context(m.codec.get(), raw->streams[m.stream]->codecpar)) < 0)
    m.fail("reading its codec parameters", err);
  m.codec->thread_count = 1;  // the solver's cores are busy elsewhere; decoding is cheap
  if ((err = avcodec_open2(m.codec.get(), decoder, nullptr)) < 0) m.fail("opening its decoder", err);
}

VideoReader::~VideoReader() = default;
VideoReader::VideoReader(VideoReader&&) noexcept = default;
VideoReader& VideoReader::operator=(VideoReader&&) noexcept = default;

int VideoReader::width() const { return impl_->codec->width; }
int VideoReader::height() const { return impl_->codec->height; }

bool VideoReader::next(Frame& out) {
  Impl& m = *impl_;
  if (!m.decode_one()) return false;
  const AVFrame& f = *m.frame;
  m.sws.reset(sws_getCachedContext(m.sws.release(), f.width, f.height, static_cast<AVPixelFormat>(f.format),
                                   f.width, f.height, AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr));
  if (!m.sws) throw std::runtime_error("cannot read video '" + m.path + "': no conversion to RGBA");
  out.resize(f.width, f.height);
  std::uint8_t* planes[1] = {out.rgba.data()};
  const int strides[1] = {static_cast<int>(out.stride())};
  sws_scale(m.sws.get(), f.data, f.linesize, 0, f.height, planes, strides);
  av_frame_unref(m.frame.get());
  return true;
}

}  // namespace overtop::render
