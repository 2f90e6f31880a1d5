#pragma once
// One line of text built in a fixed buffer: numbers without printf, whose
// float formatting pulls newlib's heap into a bare-metal image.
#include <cmath>
#include <cstdint>

namespace vigil::firmware {

class TextLine {
 public:
  static constexpr int kCapacity = 320;  // the longest line, the target's result, is 213

  TextLine& str(const char* s) {
    while (*s != '\0') put(*s++);
    return *this;
  }
  TextLine& integer(long long v) {
    if (v < 0) {
      put('-');
      v = -v;
    }
    char digits[24];
    int n = 0;
    do {
      digits[n++] = char('0' + v % 10);
      v /= 10;
    } while (v > 0 && n < 24);
    while (n > 0) put(digits[--n]);
    return *this;
  }
  // Fixed-point with `decimals` digits, rounded half away from zero.
  TextLine& fixed(double v, int decimals) {
    if (std::isnan(v)) return str("nan");
    if (std::isinf(v)) return str(v < 0 ? "-inf" : "inf");
    if (v < 0) {
      put('-');
      v = -v;
    }
    long long scale = 1;
    for (int d = 0; d < decimals; ++d) scale *= 10;
    if (v * double(scale) > 9e17) return str("big");
    const long long q = (long long)(v * double(scale) + 0.5);
    integer(q / scale);
    if (decimals > 0) {
      put('.');
      long long frac = q % scale;
      for (long long s = scale / 10; s > 0; s /= 10) {
        put(char('0' + frac / s));
        frac %= s;
      }
    }
    return *this;
  }
  const char* c_str() {
    buf_[len_] = '\0';
    return buf_;
  }

 private:
  // A full line drops what does not fit, but keeps its end of line, so the
  // next line is never glued to it (a parser reads lines).
  void put(char c) {
    if (len_ < kCapacity)
      buf_[len_++] = c;
    else if (c == '\n')
      buf_[kCapacity - 1] = '\n';
  }
  char buf_[kCapacity + 1] = {};
  int len_ = 0;
};

}  // namespace vigil::firmware
