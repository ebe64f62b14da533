#include "hal/can/sdo.hpp"

namespace cograsp::hal::can::sdo {
namespace {

Frame frame(std::uint32_t id) {
  Frame f;
  f.id = id;
  f.length = 8;
  return f;
}

void put_address(Frame& f, std::uint16_t index, std::uint8_t subindex) {
  store_u16le(index, f.data + 1);
  f.data[3] = subindex;
}

Frame abort_frame(std::uint32_t id, std::uint16_t index, std::uint8_t subindex, std::uint32_t code) {
  Frame f = frame(id);
  f.data[0] = 0x80;
  put_address(f, index, subindex);
  store_u32le(code, f.data + 4);
  return f;
}

}  // namespace

void Client::fail(Status s, std::uint32_t code) {
  status_ = s, abort_code_ = code, phase_ = Phase::none;
  size_ = 0;  // a failed upload has no data (and not the size a bad reply announced)
}

bool Client::start_download(std::uint8_t node, std::uint16_t index, std::uint8_t subindex, const std::uint8_t* data,
                            std::size_t size, std::uint32_t timeout_cycles, Frame& out) {
  if (status_ == Status::busy || size == 0 || size > kMaxData) return false;
  node_ = node, index_ = index, subindex_ = subindex, size_ = size, done_ = 0, toggle_ = false;
  for (std::size_t i = 0; i < size; ++i) data_[i] = data[i];
  cycles_ = 0, timeout_ = timeout_cycles, abort_code_ = 0, status_ = Status::busy;
  out = frame(kRequestBase + node);
  put_address(out, index, subindex);
  if (size <= 4) {  // expedited: ccs 1, n = 4 - size, e, s
    out.data[0] = static_cast<std::uint8_t>(0x20 | ((4 - size) << 2) | 0x03);
    for (std::size_t i = 0; i < size; ++i) out.data[4 + i] = data[i];
    done_ = size;
  } else {  // segmented: ccs 1, s, the size in bytes 4..7
    out.data[0] = 0x21;
    store_u32le(static_cast<std::uint32_t>(size), out.data + 4);
  }
  phase_ = Phase::initiate_download;
  return true;
}

bool Client::start_upload(std::uint8_t node, std::uint16_t index, std::uint8_t subindex, std::uint32_t timeout_cycles,
                          Frame& out) {
  if (status_ == Status::busy) return false;
  node_ = node, index_ = index, subindex_ = subindex, size_ = 0, done_ = 0, toggle_ = false;
  cycles_ = 0, timeout_ = timeout_cycles, abort_code_ = 0, status_ = Status::busy;
  out = frame(kRequestBase + node);
  out.data[0] = 0x40;
  put_address(out, index, subindex);
  phase_ = Phase::initiate_upload;
  return true;
}

void Client::next_download_segment(Frame& out) {
  const std::size_t n = size_ - done_ < 7 ? size_ - done_ : 7;
  const bool last = done_ + n == size_;
  out = frame(kRequestBase + node_);
  out.data[0] = static_cast<std::uint8_t>((toggle_ ? 0x10 : 0) | ((7 - n) << 1) | (last ? 1 : 0));
  for (std::size_t i = 0; i < n; ++i) out.data[1 + i] = data_[done_ + i];
  done_ += n;
}

bool Client::on_frame(const Frame& in, Frame& out, bool& send) {
  send = false;
  if (status_ != Status::busy || in.id != kResponseBase + node_ || in.fd || in.error) return false;
  if (in.length != 8) {
    fail(Status::protocol_error, abort_code::bad_command);
    return true;
  }
  const std::uint8_t cmd = in.data[0];
  if (cmd == 0x80) {
    fail(Status::aborted_by_server, load_u32le(in.data + 4));
    return true;
  }
  const bool addressed = load_u16le(in.data + 1) == index_ && in.data[3] == subindex_;
  cycles_ = 0;
  switch (phase_) {
    case Phase::initiate_download:
      if ((cmd & 0xE0) != 0x60 || !addressed) break;
      if (done_ == size_) {
        status_ = Status::done, phase_ = Phase::none;
      } else {
        phase_ = Phase::download_segments;
        next_download_segment(out);
        send = true;
      }
      return true;
    case Phase::download_segments: {
      if ((cmd & 0xE0) != 0x20) break;
      if (((cmd & 0x10) != 0) != toggle_) {
        fail(Status::protocol_error, abort_code::toggle_bit);
        out = abort_frame(kRequestBase + node_, index_, subindex_, abort_code::toggle_bit), send = true;
        return true;
      }
      toggle_ = !toggle_;
      if (done_ == size_) {
        status_ = Status::done, phase_ = Phase::none;
      } else {
        next_download_segment(out);
        send = true;
      }
      return true;
    }
    case Phase::initiate_upload:
      if ((cmd & 0xE0) != 0x40 || !addressed) break;
      if (cmd & 0x02) {  // expedited: n bytes unused when s is set, else 4 bytes
        const std::size_t n = (cmd & 0x01) ? 4 - ((cmd >> 2) & 0x03) : 4;
        for (std::size_t i = 0; i < n; ++i) data_[i] = in.data[4 + i];
        size_ = n, status_ = Status::done, phase_ = Phase::none;
        return true;
      }
      size_ = (cmd & 0x01) ? load_u32le(in.data + 4) : kMaxData;
      if (size_ > kMaxData) {
        fail(Status::protocol_error, abort_code::length_mismatch);
        out = abort_frame(kRequestBase + node_, index_, subindex_, abort_code::length_mismatch), send = true;
        return true;
      }
      phase_ = Phase::upload_segments;
      out = frame(kRequestBase + node_);
      out.data[0] = 0x60;  // upload segment request, toggle 0
      send = true;
      return true;
    case Phase::upload_segments: {
      if ((cmd & 0xE0) != 0x00) break;
      if (((cmd & 0x10) != 0) != toggle_) {
        fail(Status::protocol_error, abort_code::toggle_bit);
        out = abort_frame(kRequestBase + node_, index_, subindex_, abort_code::toggle_bit), send = true;
        return true;
      }
      const std::size_t n = 7 - ((cmd >> 1) & 0x07);
      if (done_ + n > size_) {
        fail(Status::protocol_error, abort_code::length_mismatch);
        out = abort_frame(kRequestBase + node_, index_, subindex_, abort_code::length_mismatch), send = true;
        return true;
      }
      for (std::size_t i = 0; i < n; ++i) data_[done_ + i] = in.data[1 + i];
      done_ += n;
      toggle_ = !toggle_;
      if (cmd & 0x01) {
        size_ = done_, status_ = Status::done, phase_ = Phase::none;
      } else {
        out = frame(kRequestBase + node_);
        out.data[0] = static_cast<std::uint8_t>(0x60 | (toggle_ ? 0x10 : 0));
        send = true;
      }
      return true;
    }
    case Phase::none:
      return false;
  }
  // A response of the wrong kind for this phase (or for another object): the transfer is lost.
  fail(Status::protocol_error, abort_code::bad_command);
  out = abort_frame(kRequestBase + node_, index_, subindex_, abort_code::bad_command), send = true;
  return true;
}

void Client::tick() {
  if (status_ == Status::busy && ++cycles_ > timeout_) fail(Status::timed_out, abort_code::timeout);
}

bool Server::on_request(const Frame& in, Frame& out) {
  if (in.id != kRequestBase + node_ || in.fd || in.error) return false;
  const std::uint32_t response = kResponseBase + node_;
  if (in.length != 8) {
    out = abort_frame(response, index_, subindex_, abort_code::bad_command);
    downloading_ = uploading_ = false;
    return true;
  }
  const std::uint8_t cmd = in.data[0];
  const unsigned ccs = cmd >> 5;
  out = frame(response);
  switch (ccs) {
    case 1: {  // initiate download
      index_ = load_u16le(in.data + 1), subindex_ = in.data[3];
      put_address(out, index_, subindex_);
      if (cmd & 0x02) {  // expedited
        const std::size_t n = (cmd & 0x01) ? 4 - ((cmd >> 2) & 0x03) : 4;
        const std::uint32_t code = od_->write(index_, subindex_, in.data + 4, n);
        if (code) {
          out = abort_frame(response, index_, subindex_, code);
          return true;
        }
        out.data[0] = 0x60;
        return true;
      }
      size_ = (cmd & 0x01) ? load_u32le(in.data + 4) : 0;
      if (size_ == 0 || size_ > kMaxData) {
        out = abort_frame(response, index_, subindex_, abort_code::length_mismatch);
        return true;
      }
      done_ = 0, toggle_ = false, downloading_ = true, uploading_ = false;
      out.data[0] = 0x60;
      return true;
    }
    case 0: {  // download segment
      if (!downloading_ || ((cmd & 0x10) != 0) != toggle_) {
        const std::uint32_t code = downloading_ ? abort_code::toggle_bit : abort_code::bad_command;
        downloading_ = false;
        out = abort_frame(response, index_, subindex_, code);
        return true;
      }
      const std::size_t n = 7 - ((cmd >> 1) & 0x07);
      if (done_ + n > size_) {
        downloading_ = false;
        out = abort_frame(response, index_, subindex_, abort_code::length_mismatch);
        return true;
      }
      for (std::size_t i = 0; i < n; ++i) buffer_[done_ + i] = in.data[1 + i];
      done_ += n;
      out.data[0] = static_cast<std::uint8_t>(0x20 | (toggle_ ? 0x10 : 0));
      toggle_ = !toggle_;
      if (cmd & 0x01) {
        downloading_ = false;
        const std::uint32_t code =
            done_ == size_ ? od_->write(index_, subindex_, buffer_, size_) : abort_code::length_mismatch;
        if (code) out = abort_frame(response, index_, subindex_, code);
      }
      return true;
    }
    case 2: {  // initiate upload
      index_ = load_u16le(in.data + 1), subindex_ = in.data[3];
      std::size_t n = kMaxData;
      const std::uint32_t code = od_->read(index_, subindex_, buffer_, n);
      if (code) {
        out = abort_frame(response, index_, subindex_, code);
        return true;
      }
      put_address(out, index_, subindex_);
      if (n <= 4) {
        out.data[0] = static_cast<std::uint8_t>(0x40 | ((4 - n) << 2) | 0x03);
        for (std::size_t i = 0; i < n; ++i) out.data[4 + i] = buffer_[i];
        return true;
      }
      size_ = n, done_ = 0, toggle_ = false, uploading_ = true, downloading_ = false;
      out.data[0] = 0x41;
      store_u32le(static_cast<std::uint32_t>(n), out.data + 4);
      return true;
    }
    case 3: {  // upload segment
      if (!uploading_ || ((cmd & 0x10) != 0) != toggle_) {
        const std::uint32_t code = uploading_ ? abort_code::toggle_bit : abort_code::bad_command;
        uploading_ = false;
        out = abort_frame(response, index_, subindex_, code);
        return true;
      }
      const std::size_t n = size_ - done_ < 7 ? size_ - done_ : 7;
      const bool last = done_ + n == size_;
      out.data[0] = static_cast<std::uint8_t>((toggle_ ? 0x10 : 0) | ((7 - n) << 1) | (last ? 1 : 0));
      for (std::size_t i = 0; i < n; ++i) out.data[1 + i] = buffer_[done_ + i];
      done_ += n;
      toggle_ = !toggle_;
      uploading_ = !last;
      return true;
    }
    case 4:  // abort from the client
      downloading_ = uploading_ = false;
      return false;
    default:
      out = abort_frame(response, load_u16le(in.data + 1), in.data[3], abort_code::bad_command);
      return true;
  }
}

}  // namespace cograsp::hal::can::sdo
