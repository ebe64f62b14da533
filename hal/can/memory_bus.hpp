// An in-memory CAN bus for tests: every frame one attached port sends is received by every other
// port, in order, as a broadcast medium does. Host side.
#pragma once

#include <deque>
#include <vector>

#include "hal/can/bus.hpp"

namespace cograsp::hal::can {

class MemoryBus {
 public:
  class Port final : public Bus {
   public:
    virtual ~Port() = default;
    bool send(const Frame& f) override {
      for (Port* p : bus_->ports_)
        if (p != this) p->inbox_.push_back(f);
      ++bus_->frames_;
      return true;
    }
    bool receive(Frame& f) override {
      if (inbox_.empty()) return false;
      f = inbox_.front();
      inbox_.pop_front();
      return true;
    }
    std::deque<Frame> inbox_;

   private:
    friend class MemoryBus;
    MemoryBus* bus_ = nullptr;
  };

  Port& attach() {
    ports_.push_back(new Port());
    ports_.back()->bus_ = this;
    return *ports_.back();
  }
  ~MemoryBus() {
    for (Port* p : ports_) delete p;
  }
  long frames() const { return frames_; }

 private:
  std::vector<Port*> ports_;
  long frames_ = 0;
};

}  // namespace cograsp::hal::can
