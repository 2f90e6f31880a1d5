#pragma once
// A line-oriented text output for targets' summaries (stdout on posix,
// semihosting on bare metal). Not for the loop's hot path.
namespace vigil::hal {

class Console {
 public:
  virtual void write(const char* text) = 0;

 protected:
  ~Console() = default;
};

}  // namespace vigil::hal
