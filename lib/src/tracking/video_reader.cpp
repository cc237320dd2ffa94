// The only file that includes FFmpeg's headers.
#include "fapkit/tracking/video_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "core/file_kind_registry.hpp"
#include "fapkit/core/error.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libswscale/swscale.h>
}

namespace fapkit {
namespace {

std::string ffmpeg_message(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

// Bytes in memory as FFmpeg's input, for VideoReader(bytes, name).
struct MemoryInput {
  std::string_view bytes;
  std::size_t position = 0;

  static int read(void* opaque, std::uint8_t* buffer, int size) {
    auto& in = *static_cast<MemoryInput*>(opaque);
    const std::size_t count = std::min(std::size_t(size), in.bytes.size() - in.position);
    if (count == 0) return AVERROR_EOF;
    std::memcpy(buffer, in.bytes.data() + in.position, count);
    in.position += count;
    return int(count);
  }
  static std::int64_t seek(void* opaque, std::int64_t offset, int whence) {
    auto& in = *static_cast<MemoryInput*>(opaque);
    const auto size = std::int64_t(in.bytes.size());
    std::int64_t target = 0;
    switch (whence & ~AVSEEK_FORCE) {
      case AVSEEK_SIZE: return size;
      case SEEK_SET: target = offset; break;
      case SEEK_CUR: target = std::int64_t(in.position) + offset; break;
      case SEEK_END: target = size + offset; break;
      default: return AVERROR(EINVAL);
    }
    if (target < 0 || target > size) return AVERROR(EINVAL);
    in.position = std::size_t(target);
    return target;
  }
};

constexpr int memory_buffer_size = 1 << 15;

}  // namespace

struct VideoReader::Impl {
  Impl(std::string name_, const VideoReadOptions& options_) : name(std::move(name_)), options(options_) {}

  ~Impl() {
    sws_freeContext(scaler);
    av_frame_free(&decoded);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
    if (io) {
      av_freep(&io->buffer);
      avio_context_free(&io);
    }
  }

  [[noreturn]] void fail(const std::string& message) const { throw ParseError({name}, message); }
  [[noreturn]] void fail_at_frame(const std::string& message) const {
    fail(fmt::format("frame {}: {}", frames_read, message));
  }

  void open_file() {
    AVDictionary* settings = nullptr;
    av_dict_set(&settings, "protocol_whitelist", "file,pipe", 0);  // never the network, whatever the name says
    const int status = avformat_open_input(&format, name.c_str(), nullptr, &settings);
    av_dict_free(&settings);
    if (status == AVERROR(ENOENT) || status == AVERROR(EACCES) || status == AVERROR(EISDIR))
      throw IoError({name}, fmt::format("cannot open: {}", ffmpeg_message(status)));
    if (status < 0) fail(fmt::format("not a video FFmpeg reads ({})", ffmpeg_message(status)));
    start();
  }

  void open_memory(std::string_view bytes) {
    memory.bytes = bytes;
    auto* buffer = static_cast<std::uint8_t*>(av_malloc(memory_buffer_size));
    if (!buffer) throw std::bad_alloc();
    io = avio_alloc_context(buffer, memory_buffer_size, 0, &memory, &MemoryInput::read, nullptr, &MemoryInput::seek);
    if (!io) {
      av_free(buffer);
      throw std::bad_alloc();
    }
    format = avformat_alloc_context();
    if (!format) throw std::bad_alloc();
    format->pb = io;
    format->flags |= AVFMT_FLAG_CUSTOM_IO;
    const int status = avformat_open_input(&format, name.c_str(), nullptr, nullptr);
    if (status < 0) fail(fmt::format("not a video FFmpeg reads ({})", ffmpeg_message(status)));
    start();
  }

  void start() {
    if (const int status = avformat_find_stream_info(format, nullptr); status < 0)
      fail(fmt::format("not a video FFmpeg reads ({})", ffmpeg_message(status)));
    const AVCodec* decoder = nullptr;
    stream = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
    if (stream == AVERROR_STREAM_NOT_FOUND) fail(fmt::format("no video stream (a {} file)", format->iformat->name));
    if (stream < 0 || !decoder)
      fail(fmt::format("no decoder for its video stream ({})", avcodec_get_name(format->streams[stream < 0 ? 0 : stream]->codecpar->codec_id)));
    const AVStream* video = format->streams[stream];
    const AVCodecParameters* parameters = video->codecpar;
    check_size(parameters->width, parameters->height);
    codec = avcodec_alloc_context3(decoder);
    if (!codec) throw std::bad_alloc();
    if (avcodec_parameters_to_context(codec, parameters) < 0) fail("its video stream's parameters are unusable");
    codec->err_recognition |= AV_EF_EXPLODE;  // damaged data stops the decoder instead of being concealed
    codec->thread_count = 1;                  // the caller decides how many cores work
    if (const int status = avcodec_open2(codec, decoder, nullptr); status < 0)
      fail(fmt::format("cannot decode its {} stream ({})", decoder->name, ffmpeg_message(status)));
    packet = av_packet_alloc();
    decoded = av_frame_alloc();
    if (!packet || !decoded) throw std::bad_alloc();

    time_base = av_q2d(video->time_base);
    start_time = video->start_time != AV_NOPTS_VALUE ? video->start_time : 0;
    const AVRational rate = video->avg_frame_rate.num > 0 ? video->avg_frame_rate : video->r_frame_rate;
    info = {parameters->width, parameters->height, rate.num > 0 && rate.den > 0 ? av_q2d(rate) : 0.0,
            video->nb_frames > 0 ? std::optional<long long>(video->nb_frames) : std::nullopt, format->iformat->name,
            decoder->name};
  }

  void check_size(int width, int height) const {
    if (width < 1 || height < 1) fail(fmt::format("a video frame of {}x{} pixels", width, height));
    if (std::size_t(width) * std::size_t(height) > options.max_pixels)
      fail(fmt::format("{}x{} frames are larger than the {} pixels accepted", width, height, options.max_pixels));
  }

  // The decoded frame as grey pixels and its time.
  void convert(VideoFrame& frame) {
    check_size(decoded->width, decoded->height);
    scaler = sws_getCachedContext(scaler, decoded->width, decoded->height, AVPixelFormat(decoded->format),
                                  decoded->width, decoded->height, AV_PIX_FMT_GRAY8, SWS_POINT, nullptr, nullptr, nullptr);
    if (!scaler) fail_at_frame(fmt::format("its pixel format ({}) cannot be converted", decoded->format));
    frame.image.width = decoded->width;
    frame.image.height = decoded->height;
    frame.image.channels = 1;
    frame.image.pixels.resize(std::size_t(decoded->width) * std::size_t(decoded->height));
    std::uint8_t* planes[4] = {frame.image.pixels.data(), nullptr, nullptr, nullptr};
    int strides[4] = {decoded->width, 0, 0, 0};
    if (sws_scale(scaler, decoded->data, decoded->linesize, 0, decoded->height, planes, strides) != decoded->height)
      fail_at_frame("its pixels cannot be converted");
    frame.index = frames_read;
    const std::int64_t pts = decoded->best_effort_timestamp;
    frame.time = pts != AV_NOPTS_VALUE ? double(pts - start_time) * time_base
                                       : (info.fps > 0 ? double(frames_read) / info.fps : 0.0);
    ++frames_read;
  }

  // Feeds packets until the decoder gives a frame; false when the stream is over.
  bool decode_next() {
    for (;;) {
      const int received = avcodec_receive_frame(codec, decoded);
      if (received == 0) return true;
      if (received == AVERROR_EOF) return false;
      if (received != AVERROR(EAGAIN)) fail_at_frame(fmt::format("the decoder stopped ({})", ffmpeg_message(received)));
      if (flushing) return false;
      send_packet();
    }
  }

  void send_packet() {
    for (;;) {
      const int status = av_read_frame(format, packet);
      if (status == AVERROR_EOF) {
        flushing = true;
        avcodec_send_packet(codec, nullptr);
        return;
      }
      if (status < 0) fail_at_frame(fmt::format("the container cannot be read further ({})", ffmpeg_message(status)));
      if (packet->stream_index != stream) {
        av_packet_unref(packet);
        continue;
      }
      ++packets;
      const bool corrupt = packet->flags & AV_PKT_FLAG_CORRUPT;
      const int sent = avcodec_send_packet(codec, packet);
      av_packet_unref(packet);
      if (corrupt) fail_at_frame("the container marks its data corrupt (a truncated file?)");
      if (sent < 0 && sent != AVERROR(EAGAIN)) fail_at_frame(fmt::format("damaged data ({})", ffmpeg_message(sent)));
      return;
    }
  }

  bool next(VideoFrame& frame) {
    if (finished) return false;
    if (!decode_next()) {
      finished = true;
      // Frames the decoder drops (an edit list's) are still in the container: its packets count.
      if (info.frames && packets < *info.frames)
        fail_at_frame(fmt::format("the video ends here, after {} of the {} frames its container declares (a truncated "
                                  "file?)",
                                  packets, *info.frames));
      if (frames_read == 0) fail("no frame could be decoded");
      return false;
    }
    convert(frame);
    av_frame_unref(decoded);
    return true;
  }

  std::string name;
  VideoReadOptions options;
  MemoryInput memory;
  AVIOContext* io = nullptr;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* decoded = nullptr;
  SwsContext* scaler = nullptr;
  int stream = -1;
  double time_base = 0;
  std::int64_t start_time = 0;
  VideoInfo info;
  long long frames_read = 0;
  long long packets = 0;  // of the video stream
  bool flushing = false, finished = false;
};

VideoReader::VideoReader(const std::string& path, const VideoReadOptions& options)
    : impl_(std::make_unique<Impl>(path, options)) {
  av_log_set_level(AV_LOG_QUIET);  // FFmpeg's own messages would go to stderr; its errors become ours
  impl_->open_file();
}

VideoReader::VideoReader(std::string_view bytes, const std::string& name, const VideoReadOptions& options)
    : impl_(std::make_unique<Impl>(name, options)) {
  av_log_set_level(AV_LOG_QUIET);
  impl_->open_memory(bytes);
}

VideoReader::~VideoReader() = default;

const VideoInfo& VideoReader::info() const { return impl_->info; }
const std::string& VideoReader::name() const { return impl_->name; }
bool VideoReader::next(VideoFrame& frame) { return impl_->next(frame); }
long long VideoReader::frames_read() const { return impl_->frames_read; }

namespace {

constexpr std::string_view video_extensions[] = {".mp4", ".m4v", ".mov", ".mkv", ".webm", ".avi", ".mpg",
                                                 ".mpeg", ".ts", ".ogv", ".wmv", ".3gp"};
constexpr FileKind video_kind{"video", FileFamily::video, 0, "a video", video_extensions};

// The containers' signatures, as their formats define them.
struct Signature {
  std::size_t offset;
  std::string_view bytes;
};
constexpr Signature video_signatures[] = {
    {4, "ftyp"},                                  // MP4, QuickTime, 3GP (ISO base media)
    {0, "\x1A\x45\xDF\xA3"},                      // Matroska, WebM (EBML)
    {8, "AVI "},                                  // RIFF AVI
    {0, "OggS"},
    {0, "FLV\x01"},
    {0, std::string_view("\x00\x00\x01\xBA", 4)},  // MPEG program stream
    {0, "\x30\x26\xB2\x75\x8E\x66\xCF\x11"},      // ASF (WMV)
};

}  // namespace

namespace detail {

extern "C" void fapkit_register_video_file_kinds(FileKindRegistry& registry) {
  registry.add(video_kind, [](const FileHead& head) {
    for (const Signature& signature : video_signatures)
      if (const Sniffed found = signature_at(head, signature.offset, signature.bytes); found.evidence != Evidence::none)
        return found;
    return Sniffed{};
  });
}

}  // namespace detail

}  // namespace fapkit
