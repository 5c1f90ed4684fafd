#include "csv_writer.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace jumpsim {

namespace {

// Every numeric column of timeseries.csv, after t_s and phase, in the order append_timeseries_row
// writes them.
constexpr const char* kColumnNames[] = {
    "alpha1_rad",     "alpha2_rad",    "alpha3_rad",    "x_m",          "y_m",
    "dalpha1_radps",  "dalpha2_radps", "dalpha3_radps", "dx_mps",       "dy_mps",
    "phi_b_rad",      "phi_c_rad",     "dphi_b_radps",  "dphi_c_radps", "x_G_m",
    "y_G_m",          "dx_G_mps",      "dy_G_mps",      "com_rise_m",   "foot_rise_m",
    "Gamma_b_Nm",     "Gamma_c_Nm",    "Gamma_bs_Nm",   "Gamma_cs_Nm",  "Gamma_b_act_Nm",
    "Gamma_c_act_Nm", "R_x_N",         "R_y_N",         "T_J",          "V_J",
    "V_s_J",          "W_J",           "P_b_W",         "P_c_W",        "H_G_kgm2ps",
};
constexpr std::size_t kNumericColumns = sizeof(kColumnNames) / sizeof(kColumnNames[0]);
static_assert(kNumericColumns == 35);
// t_s, the longest phase name (flight_descent), the numbers, the separators, the newline, and the
// scratch room that the last number may store beyond its end.
static_assert(kMaxNumberChars + 1 + 14 + kNumericColumns * (1 + kMaxNumberChars) + 1 +
                  (kNumberScratchChars - kMaxNumberChars) <=
              kMaxTimeseriesRowChars);

inline void copy2(char* p, std::uint32_t v) {
  p[0] = static_cast<char>('0' + v / 10);
  p[1] = static_cast<char>('0' + v % 10);
}

constexpr std::uint64_t kPow10[] = {1ull,
                                    10ull,
                                    100ull,
                                    1000ull,
                                    10000ull,
                                    100000ull,
                                    1000000ull,
                                    10000000ull,
                                    100000000ull,
                                    1000000000ull,
                                    10000000000ull,
                                    100000000000ull,
                                    1000000000000ull,
                                    10000000000000ull,
                                    100000000000000ull,
                                    1000000000000000ull,
                                    10000000000000000ull,
                                    100000000000000000ull,
                                    1000000000000000000ull,
                                    10000000000000000000ull};

// Decimal digits of 0 < n < 10^19.
inline int count_digits(std::uint64_t n) {
  const int t = ((64 - __builtin_clzll(n)) * 1233) >> 12;  // floor(log10(2^bits))
  return t + (n >= kPow10[t] ? 1 : 0);
}

static_assert(std::endian::native == std::endian::little, "the digit words are stored LSB first");

// The 8 decimal digits of v < 10^8 as the ASCII bytes of a little-endian word (first digit in the
// lowest byte), without a table or a loop (SWAR: 4 + 4 digits, then 2 + 2, then 1 + 1, all lanes
// at once; the multiply-shift divisions are exact in these ranges).
inline std::uint64_t digits8(std::uint32_t v) {
  const std::uint64_t merged = (v / 10000) | (static_cast<std::uint64_t>(v % 10000) << 32);
  const std::uint64_t hundreds_hi = ((merged * 10486) >> 20) & 0x0000007F0000007Full;  // / 100
  const std::uint64_t hundreds = ((merged - 100 * hundreds_hi) << 16) + hundreds_hi;
  std::uint64_t tens = ((hundreds * 103) >> 10) & 0x000F000F000F000Full;  // / 10
  tens += (hundreds - 10 * tens) << 8;
  return tens + 0x3030303030303030ull;
}

inline void store8(char* p, std::uint64_t w) { std::memcpy(p, &w, 8); }

__extension__ using uint128 = unsigned __int128;

// 16 digit bytes held in two words (lo = the first 8), shifted right by `bytes` (0..15).
struct Digits16 {
  std::uint64_t lo, hi;
  void store(char* p) const {
    store8(p, lo);
    store8(p + 8, hi);
  }
  Digits16 drop(int bytes) const {
    const uint128 x = (static_cast<uint128>(hi) << 64) | lo;
    const uint128 y = x >> (8 * bytes);
    return {static_cast<std::uint64_t>(y), static_cast<std::uint64_t>(y >> 64)};
  }
};

// fmt's layout of a shortest decimal significand × 10^exponent (fmt::detail::do_write_float with
// default specs): exponent notation when the decimal exponent of the leading digit is < -4 or
// >= 16, at least two exponent digits; otherwise fixed, without a trailing ".0".
// The significand is scaled to exactly 17 digits (the most a shortest double needs; the digits
// past the n significant ones are zeros) and kept in registers: the leading digit and 16 more in
// two words. The sign, the digit count and the position of the decimal point, which are random
// from one number to the next, only move fixed-size stores: few mispredicted branches and no
// byte-by-byte copies. It may therefore store up to kNumberScratchChars bytes at p, of which the
// returned end keeps at most kMaxNumberChars.
[[gnu::noinline]] char* write_nonzero(char* p, double v) noexcept {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  if ((bits & 0x7ff0000000000000ull) == 0x7ff0000000000000ull) [[unlikely]] {
    if (std::isnan(v)) {
      std::memcpy(p, "nan", 3);
      return p + 3;
    }
    if (v < 0) *p++ = '-';
    std::memcpy(p, "inf", 3);
    return p + 3;
  }
  *p = '-';
  p += bits >> 63;
  const auto dec = fmt::detail::dragonbox::to_decimal(std::fabs(v));
  const int n = count_digits(dec.significand);
  const std::uint64_t s17 = dec.significand * kPow10[17 - n];  // 10^16 <= s17 < 10^17
  const std::uint64_t lead = s17 / 10000000000000000ull;
  const std::uint64_t rest = s17 - lead * 10000000000000000ull;
  const std::uint64_t mid = rest / 100000000;
  const Digits16 tail{digits8(static_cast<std::uint32_t>(mid)),
                      digits8(static_cast<std::uint32_t>(rest - mid * 100000000))};
  const char d0 = static_cast<char>('0' + lead);
  const int e = dec.exponent;
  const int out_exp = n + e - 1;  // decimal exponent of the leading digit
  if (out_exp >= -4 && out_exp < 16) [[likely]] {
    const int int_digits = n + e;
    if (e >= 0) {
      // 1234e2 -> 123400 (n + e <= 16: the scaled digits end in the zeros)
      p[0] = d0;
      tail.store(p + 1);
      return p + int_digits;
    }
    if (int_digits > 0) {
      // 1234e-2 -> 12.34 (1 <= int_digits <= 16)
      p[0] = d0;
      tail.store(p + 1);
      p[int_digits] = '.';
      tail.drop(int_digits - 1).store(p + int_digits + 1);
      return p + n + 1;
    }
    // 1234e-6 -> 0.001234 (at most 3 zeros after the point)
    const int zeros = -int_digits;
    std::memcpy(p, "0.000000", 8);
    p[2 + zeros] = d0;
    tail.store(p + 3 + zeros);
    return p + 2 + zeros + n;
  }
  // d[.ddd]e±XX
  p[0] = d0;
  p[1] = '.';
  tail.store(p + 2);
  p += n > 1 ? n + 1 : 1;
  p[0] = 'e';
  p[1] = out_exp < 0 ? '-' : '+';
  int x = out_exp < 0 ? -out_exp : out_exp;
  p += 2;
  if (x >= 100) {
    *p++ = static_cast<char>('0' + x / 100);
    x %= 100;
  }
  copy2(p, static_cast<std::uint32_t>(x));
  return p + 2;
}

// Zeros (a quarter of the time series: springs off, no ground reaction in flight) never reach
// dragonbox.
[[gnu::always_inline]] inline char* put(char* p, double v) noexcept {
  if (v == 0.0) {
    *p = '0';
    return p + 1;
  }
  return write_nonzero(p, v);
}

[[gnu::always_inline]] inline char* put_field(char* p, double v) noexcept {
  *p = ',';
  return put(p + 1, v);
}

// A field already written: its value and its text ",…" at [begin, end).
struct Field {
  double value;
  char* begin;
  char* end;
};

[[gnu::always_inline]] inline Field field(char* p, double v) noexcept {
  return {v, p, put_field(p, v)};
}

// ",v", copied from `same` when v is the same double (same bits: 0 and −0 both print "0").
[[gnu::always_inline]] inline char* put_field_like(char* p, double v, const Field& same) noexcept {
  if (std::bit_cast<std::uint64_t>(v) != std::bit_cast<std::uint64_t>(same.value))
    return put_field(p, v);
  const auto n = static_cast<std::size_t>(same.end - same.begin);
  std::memmove(p, same.begin, n);
  return p + n;
}

char* put_text(char* p, std::string_view s) {
  std::memcpy(p, s.data(), s.size());
  return p + s.size();
}

}  // namespace

char* write_number(char* p, double v) noexcept { return put(p, v); }

std::string timeseries_header() {
  std::string h = "t_s,phase";
  for (const char* name : kColumnNames) {
    h += ',';
    h += name;
  }
  h += '\n';
  return h;
}

void append_timeseries_row(fmt::memory_buffer& out, const Sample& s) {
  // Formats straight into the buffer: room for the longest row, then trimmed to what was written
  // (resize neither fills nor regrows once the capacity is there).
  const std::size_t start = out.size();
  out.resize(start + kMaxTimeseriesRowChars);
  char* const row = out.data() + start;
  char* p = put(row, s.t);
  *p++ = ',';
  p = put_text(p, phase_name(s.phase));
  // The order of kColumnNames. Three columns usually repeat an earlier one (the foot height is y
  // in flight; without springs the actuator torques are the joint torques): when the value is
  // the same double, its text is copied instead of formatted again.
  for (int i = 0; i < 4; ++i) p = put_field(p, s.q[i]);
  const Field y = field(p, s.q[4]);
  p = y.end;
  for (int i = 0; i < 5; ++i) p = put_field(p, s.qd[i]);
  p = put_field(p, s.phi_b);
  p = put_field(p, s.phi_c);
  p = put_field(p, s.dphi_b);
  p = put_field(p, s.dphi_c);
  p = put_field(p, s.G.x);
  p = put_field(p, s.G.y);
  p = put_field(p, s.G.dx);
  p = put_field(p, s.G.dy);
  p = put_field(p, s.com_rise);
  p = put_field_like(p, s.foot_rise, y);
  const Field gb = field(p, s.Gamma_b);
  const Field gc = field(gb.end, s.Gamma_c);
  p = gc.end;
  p = put_field(p, s.Gamma_bs);
  p = put_field(p, s.Gamma_cs);
  p = put_field_like(p, s.Gamma_b_act, gb);
  p = put_field_like(p, s.Gamma_c_act, gc);
  p = put_field(p, s.R_x);
  p = put_field(p, s.R_y);
  p = put_field(p, s.T);
  p = put_field(p, s.V);
  p = put_field(p, s.V_s);
  p = put_field(p, s.W);
  p = put_field(p, s.P_b);
  p = put_field(p, s.P_c);
  p = put_field(p, s.H_G);
  *p++ = '\n';
  out.resize(start + static_cast<std::size_t>(p - row));
}

std::string events_header() {
  return "event,t_s,phase_from,phase_to,alpha1_rad,alpha2_rad,alpha3_rad,y_m,dy_mps,phi_b_rad,"
         "phi_c_rad,y_G_m,dy_G_mps,com_rise_m,R_y_N,Gamma_b_Nm,Gamma_c_Nm,W_J\n";
}

std::string events_csv(const std::vector<Event>& events) {
  std::string out = events_header();
  char line[512];
  for (const Event& e : events) {
    const Sample& s = e.after;
    out += e.name;
    char* p = line;
    p = put_field(p, e.t);
    *p++ = ',';
    p = put_text(p, phase_name(e.from));
    *p++ = ',';
    p = put_text(p, phase_name(e.to));
    for (double v : {s.q[0], s.q[1], s.q[2], s.q[4], s.qd[4], s.phi_b, s.phi_c, s.G.y, s.G.dy,
                     s.com_rise, s.R_y, s.Gamma_b, s.Gamma_c, s.W})
      p = put_field(p, v);
    *p++ = '\n';
    out.append(line, p);
  }
  return out;
}

}  // namespace jumpsim
