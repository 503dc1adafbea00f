#include "render/video_encoder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "render/libav_handles.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/dict.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace overtop::render {
namespace {

using libav::CodecContextDeleter;
using libav::FrameDeleter;
using libav::PacketDeleter;
using libav::SwsDeleter;

std::string av_error_text(int code) { return libav::error_text(code); }

[[noreturn]] void fail(const std::string& what, int code) {
  throw std::runtime_error(what + ": " + av_error_text(code));
}

// Closes the file (if it was opened) before freeing the muxer.
struct FormatContextDeleter {
  void operator()(AVFormatContext* f) const {
    if (!(f->oformat->flags & AVFMT_NOFILE)) avio_closep(&f->pb);
    avformat_free_context(f);
  }
};

}  // namespace

struct VideoEncoder::Impl {
  std::string path;
  int width = 0;
  int height = 0;
  std::unique_ptr<AVFormatContext, FormatContextDeleter> format;
  std::unique_ptr<AVCodecContext, CodecContextDeleter> codec;
  std::unique_ptr<SwsContext, SwsDeleter> sws;
  std::unique_ptr<AVFrame, FrameDeleter> frame;
  std::unique_ptr<AVPacket, PacketDeleter> packet;
  AVStream* stream = nullptr;  // owned by `format`
  std::string codec_name;
  std::string warning;
  int frames = 0;
  bool finished = false;

  // Sends `f` (nullptr: drain) and writes every packet the encoder has ready.
  void encode(const AVFrame* f) {
    int rc = avcodec_send_frame(codec.get(), f);
    if (rc < 0) fail("video encoder (" + codec_name + ") rejected a frame for '" + path + "'", rc);
    while (true) {
      rc = avcodec_receive_packet(codec.get(), packet.get());
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
      if (rc < 0) fail("video encoder (" + codec_name + ") failed for '" + path + "'", rc);
      av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      rc = av_interleaved_write_frame(format.get(), packet.get());  // takes the packet's data
      if (rc < 0) fail("cannot write video file '" + path + "'", rc);
    }
  }
};

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps,
                           const VideoOptions& options)
    : impl_(std::make_unique<Impl>()) {
  // libav and x264 print banners and statistics at the default level; keep only real errors.
  av_log_set_level(AV_LOG_ERROR);

  Impl& m = *impl_;
  m.path = path;
  m.width = width;
  m.height = height;
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0)
    throw std::runtime_error("video size " + std::to_string(width) + "x" + std::to_string(height) +
                             " for '" + path + "' must be positive and even (yuv420p)");
  if (!(fps > 0.0) || !std::isfinite(fps))
    throw std::runtime_error("video frame rate for '" + path + "' must be > 0, found " +
                             std::to_string(fps));

  AVFormatContext* raw_format = nullptr;
  int rc = avformat_alloc_output_context2(&raw_format, nullptr, "mp4", path.c_str());
  if (rc < 0) fail("cannot set up MP4 muxer for '" + path + "'", rc);
  m.format.reset(raw_format);

  const AVCodec* encoder = avcodec_find_encoder_by_name(options.encoder.c_str());
  if (!encoder) {
    encoder = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
    if (!encoder)
      throw std::runtime_error("cannot encode '" + path + "': neither " + options.encoder +
                               " nor an MPEG-4 part 2 encoder is available in libavcodec");
    m.warning = options.encoder + " encoder not found in libavcodec; writing MPEG-4 part 2 "
                "video instead (larger files, lower quality)";
  }
  m.codec_name = encoder->name;

  m.codec.reset(avcodec_alloc_context3(encoder));
  if (!m.codec) throw std::runtime_error("cannot allocate video encoder for '" + path + "'");
  AVCodecContext* c = m.codec.get();
  // Time base 1/fps and one pts per frame; av_d2q keeps rates like 29.97 exact enough.
  const AVRational rate = av_d2q(fps, 100000);
  c->width = width;
  c->height = height;
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->framerate = rate;
  c->time_base = av_inv_q(rate);
  // A keyframe each second: each one closes an MP4 fragment, so a killed run loses at most
  // about a second of video.
  c->gop_size = std::max(1, static_cast<int>(std::lround(fps)));
  // No B-frames: fragmented MP4 has no edit list to hide their reordering delay, so the video
  // would start one or two frames late; without them frame k sits exactly at k/fps (the output
  // instants' physical time) and a killed run loses fewer frames still in the encoder.
  c->max_b_frames = 0;
  c->thread_count = std::clamp(options.threads, 1, 2);
  // Frames are sRGB; tag BT.709 so players do not guess BT.601 for HD sizes.
  c->color_range = AVCOL_RANGE_MPEG;
  c->colorspace = AVCOL_SPC_BT709;
  c->color_primaries = AVCOL_PRI_BT709;
  c->color_trc = AVCOL_TRC_IEC61966_2_1;
  if (m.format->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;

  if (m.codec_name == "libx264") {
    av_opt_set(c->priv_data, "preset", options.preset.c_str(), 0);
    av_opt_set_int(c->priv_data, "crf", options.crf, 0);
  } else {
    // MPEG-4 part 2 has no CRF; a fixed quantiser of 3 looks about like x264 at CRF 20.
    c->flags |= AV_CODEC_FLAG_QSCALE;
    c->global_quality = FF_QP2LAMBDA * 3;
  }
  rc = avcodec_open2(c, encoder, nullptr);
  if (rc < 0) fail("cannot open " + m.codec_name + " encoder for '" + path + "'", rc);

  m.stream = avformat_new_stream(m.format.get(), nullptr);
  if (!m.stream) throw std::runtime_error("cannot add a video stream to '" + path + "'");
  rc = avcodec_parameters_from_context(m.stream->codecpar, c);
  if (rc < 0) fail("cannot copy encoder parameters for '" + path + "'", rc);
  m.stream->time_base = c->time_base;  // a hint; the muxer may pick a finer one
  m.stream->avg_frame_rate = rate;

  rc = avio_open(&m.format->pb, path.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) fail("cannot open video file '" + path + "'", rc);

  // Fragmented MP4: an empty moov up front and a moof+mdat per keyframe, so the file is
  // playable without the trailer (DESIGN §3).
  AVDictionary* muxer_options = nullptr;
  av_dict_set(&muxer_options, "movflags", "frag_keyframe+empty_moov+default_base_moof", 0);
  // Flush the file after every packet: otherwise the header and finished fragments may sit in
  // avio's buffer and a killed run leaves only the first few bytes.
  m.format->flags |= AVFMT_FLAG_FLUSH_PACKETS;
  rc = avformat_write_header(m.format.get(), &muxer_options);
  av_dict_free(&muxer_options);
  if (rc < 0) fail("cannot write video header to '" + path + "'", rc);
  avio_flush(m.format->pb);

  m.frame.reset(av_frame_alloc());
  m.packet.reset(av_packet_alloc());
  if (!m.frame || !m.packet) throw std::runtime_error("out of memory for video '" + path + "'");
  m.frame->format = c->pix_fmt;
  m.frame->width = width;
  m.frame->height = height;
  m.frame->color_range = c->color_range;
  m.frame->colorspace = c->colorspace;
  rc = av_frame_get_buffer(m.frame.get(), 0);
  if (rc < 0) fail("cannot allocate a video frame for '" + path + "'", rc);

  m.sws.reset(sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P,
                             SWS_BILINEAR, nullptr, nullptr, nullptr));
  if (!m.sws) throw std::runtime_error("cannot set up RGBA to yuv420p conversion for '" + path + "'");
  // Full-range RGB in, limited-range BT.709 YUV out, matching the tags above.
  const int* coefficients = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(m.sws.get(), coefficients, 1, coefficients, 0, 0, 1 << 16, 1 << 16);
}

VideoEncoder::~VideoEncoder() {
  try {
    finish();
  } catch (...) {
    // A destructor must not throw; the caller who wants the error calls finish() itself.
  }
}

VideoEncoder::VideoEncoder(VideoEncoder&&) noexcept = default;
VideoEncoder& VideoEncoder::operator=(VideoEncoder&& other) noexcept {
  if (this != &other) {
    try {
      finish();
    } catch (...) {
    }
    impl_ = std::move(other.impl_);
  }
  return *this;
}

void VideoEncoder::push(const Frame& rgba) {
  if (!impl_ || impl_->finished)
    throw std::logic_error("VideoEncoder::push after finish()");
  Impl& m = *impl_;
  if (rgba.width != m.width || rgba.height != m.height ||
      rgba.rgba.size() != static_cast<std::size_t>(m.width) * m.height * 4)
    throw std::runtime_error("frame " + std::to_string(rgba.width) + "x" +
                             std::to_string(rgba.height) + " does not match video '" + m.path +
                             "' of " + std::to_string(m.width) + "x" + std::to_string(m.height));

  // The encoder may still hold a reference to the previous picture.
  int rc = av_frame_make_writable(m.frame.get());
  if (rc < 0) fail("cannot reuse the video frame for '" + m.path + "'", rc);
  const std::uint8_t* src[1] = {rgba.rgba.data()};
  const int src_stride[1] = {m.width * 4};
  sws_scale(m.sws.get(), src, src_stride, 0, m.height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.frames;
  m.encode(m.frame.get());
  ++m.frames;
}

void VideoEncoder::finish() {
  if (!impl_ || impl_->finished) return;
  Impl& m = *impl_;
  m.finished = true;  // set first: a failure below must not make the destructor retry
  std::string error;
  try {
    m.encode(nullptr);
  } catch (const std::exception& e) {
    error = e.what();
  }
  // Write the trailer even after an encoder error, so what was muxed stays readable.
  const int rc = av_write_trailer(m.format.get());
  const int close_rc = avio_closep(&m.format->pb);
  if (!error.empty()) throw std::runtime_error(error);
  if (rc < 0) fail("cannot finalise video file '" + m.path + "'", rc);
  if (close_rc < 0) fail("cannot close video file '" + m.path + "'", close_rc);
}

int VideoEncoder::frames_written() const { return impl_ ? impl_->frames : 0; }
std::string VideoEncoder::codec_name() const { return impl_ ? impl_->codec_name : ""; }
std::string VideoEncoder::warning() const { return impl_ ? impl_->warning : ""; }

}  // namespace overtop::render
