#include "csv_writer.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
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

// The 8 decimal digits of v < 10^8 as the bytes (values 0..9) of a little-endian word (first digit
// in the lowest byte), without a table or a loop (SWAR: 4 + 4 digits, then 2 + 2, then 1 + 1, all
// lanes at once; the multiply-shift divisions are exact in these ranges).
inline std::uint64_t digit_values8(std::uint32_t v) {
  const std::uint64_t merged = (v / 10000) | (static_cast<std::uint64_t>(v % 10000) << 32);
  const std::uint64_t hundreds_hi = ((merged * 10486) >> 20) & 0x0000007F0000007Full;  // / 100
  const std::uint64_t hundreds = ((merged - 100 * hundreds_hi) << 16) + hundreds_hi;
  std::uint64_t tens = ((hundreds * 103) >> 10) & 0x000F000F000F000Full;  // / 10
  tens += (hundreds - 10 * tens) << 8;
  return tens;
}

constexpr std::uint64_t kAsciiZeros = 0x3030303030303030ull;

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

// The layout of a decimal d0.ddd… × 10^out_exp with n significant digits (no trailing zeros),
// that of fmt's "{}" (fmt::detail::do_write_float with default specs) and of printf's "%.Pg" alike:
// exponent notation when out_exp < -4 or out_exp >= kFixedBelow (fmt: 16, printf("%.12g"): 12),
// at least two exponent digits; otherwise fixed, without a trailing ".0". `d0` is the leading digit
// in ASCII, `tail` the 16 digits after it (those past the n significant ones are '0').
// The sign, the digit count and the position of the decimal point, which are random from one
// number to the next, only move fixed-size stores: few mispredicted branches and no byte-by-byte
// copies. It may therefore store up to kNumberScratchChars bytes at p, of which the returned end
// keeps at most kMaxNumberChars.
template <int kFixedBelow>
[[gnu::always_inline]] inline char* layout(char* p, char d0, const Digits16& tail, int n,
                                           int out_exp) noexcept {
  if (out_exp >= -4 && out_exp < kFixedBelow) [[likely]] {
    const int int_digits = out_exp + 1;
    if (int_digits >= n) {
      // 1234e2 -> 123400 (int_digits <= 16: the digits past n are the zeros)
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

// "nan" (any sign) or "inf" / "-inf" for a value whose exponent bits are all ones.
char* write_non_finite(char* p, double v) noexcept {
  if (std::isnan(v)) {
    std::memcpy(p, "nan", 3);
    return p + 3;
  }
  if (v < 0) *p++ = '-';
  std::memcpy(p, "inf", 3);
  return p + 3;
}

constexpr std::uint64_t kExponentBits = 0x7ff0000000000000ull;

// Shortest round trip: dragonbox's digits (at most 17), scaled to exactly 17 digits and kept in
// registers: the leading digit and 16 more in two words.
[[gnu::noinline]] char* write_nonzero(char* p, double v) noexcept {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  if ((bits & kExponentBits) == kExponentBits) [[unlikely]]
    return write_non_finite(p, v);
  *p = '-';
  p += bits >> 63;
  const auto dec = fmt::detail::dragonbox::to_decimal(std::fabs(v));
  const int n = count_digits(dec.significand);
  const std::uint64_t s17 = dec.significand * kPow10[17 - n];  // 10^16 <= s17 < 10^17
  const std::uint64_t lead = s17 / 10000000000000000ull;
  const std::uint64_t rest = s17 - lead * 10000000000000000ull;
  const std::uint64_t mid = rest / 100000000;
  const Digits16 tail{
      digit_values8(static_cast<std::uint32_t>(mid)) + kAsciiZeros,
      digit_values8(static_cast<std::uint32_t>(rest - mid * 100000000)) + kAsciiZeros};
  return layout<16>(p, static_cast<char>('0' + lead), tail, n, n + dec.exponent - 1);
}

// ---- 12 significant digits, correctly rounded (printf "%.12g") ----

// 10^(16 a) for a = -19 … 19 (the compiler rounds each literal correctly), and 10^b for b < 16
// (exact).
constexpr double kPow10Step16[] = {1e-304, 1e-288, 1e-272, 1e-256, 1e-240, 1e-224, 1e-208, 1e-192,
                                   1e-176, 1e-160, 1e-144, 1e-128, 1e-112, 1e-96,  1e-80,  1e-64,
                                   1e-48,  1e-32,  1e-16,  1e0,    1e16,   1e32,   1e48,   1e64,
                                   1e80,   1e96,   1e112,  1e128,  1e144,  1e160,  1e176,  1e192,
                                   1e208,  1e224,  1e240,  1e256,  1e272,  1e288,  1e304};
constexpr double kPow10Below16[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                    1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};

// a · 10^k for -298 <= k <= 319, with a relative error below 3 · 2^-53 (one rounded table entry,
// 10^(16 a) exact for a = 0 and 1, and two rounded products; the intermediate a · 10^(16 a) stays
// a normal double for every normal a the callers pass).
inline double scale10(double a, int k) noexcept {
  return a * kPow10Step16[(k >> 4) + 19] * kPow10Below16[k & 15];
}

// floor(e · log10(2)) for |e| <= 2620 (dragonbox's constant).
constexpr int floor_log10_pow2(int e) noexcept { return (e * 315653) >> 20; }

// The 12-digit significand 10^11 <= m < 10^12 and the decimal exponent x of a (finite, > 0):
// a ≈ m · 10^(x - 11), m the integer nearest a · 10^(11 - x).
struct Digits12 {
  std::uint64_t m;
  int x;
};

// Exact: glibc's printf, which rounds the exact binary value half to even (the definition the
// fast path is tested against). Only for subnormals and for values within ~0.001 of a rounding
// tie, about one number in 500; "%.11e" needs no heap, and the digits are read past whatever
// decimal point the locale uses.
[[gnu::noinline, gnu::cold]] Digits12 digits12_exact(double a) noexcept {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.11e", a);  // d.ddddddddddde±XX[X]
  std::uint64_t m = 0;
  const char* c = buf;
  for (; *c != 'e'; ++c)
    if (*c >= '0' && *c <= '9') m = 10 * m + static_cast<std::uint64_t>(*c - '0');
  const bool negative = c[1] == '-';
  int x = 0;
  for (c += 2; *c != '\0'; ++c) x = 10 * x + (*c - '0');
  return {m, negative ? -x : x};
}

// The fast path: one scaling by a power of ten in doubles (relative error ε < 3.4e-16, so the
// scaled value r < 10^12 is within 3.4e-4 of the exact a · 10^k), rounded to the nearest integer
// q. When |r - q| <= 0.499 the exact value is within 0.4994 of q: q is its nearest integer, and no
// tie; otherwise (r near a half-integer, about 0.2 % of values) the exact path decides.
[[gnu::always_inline]] inline Digits12 digits12(double a) noexcept {
  const auto biased = static_cast<int>(std::bit_cast<std::uint64_t>(a) >> 52);
  if (biased == 0) [[unlikely]]
    return digits12_exact(a);  // subnormal
  // 10^x0 <= a < 2 · 10^(x0 + 1): the scaled value lies in [10^11, 2 · 10^12).
  int x = floor_log10_pow2(biased - 1023);
  double r = scale10(a, 11 - x);
  if (r >= 1e12) {
    ++x;
    r = scale10(a, 11 - x);
  }
  constexpr double kRound = 0x1p52;  // adding and subtracting it rounds 0 <= r < 2^52 to even
  const double q = (r + kRound) - kRound;
  if (!(std::fabs(r - q) <= 0.499)) [[unlikely]]
    return digits12_exact(a);
  auto m = static_cast<std::uint64_t>(q);
  if (m == 1000000000000ull) {  // 999999999999.6 -> 10^12 = 1.00000000000 · 10^(x+1)
    m = 100000000000ull;
    ++x;
  }
  return {m, x};
}

[[gnu::noinline]] char* write_nonzero_g12(char* p, double v) noexcept {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  if ((bits & kExponentBits) == kExponentBits) [[unlikely]]
    return write_non_finite(p, v);
  *p = '-';
  p += bits >> 63;
  const Digits12 d = digits12(std::fabs(v));
  // The 11 digits after the leading one, then five zeros: 16 digit values in two words.
  const std::uint64_t lead = d.m / 100000000000ull;
  const std::uint64_t rest = (d.m - lead * 100000000000ull) * 100000;  // < 10^16
  const std::uint64_t mid = rest / 100000000;
  const std::uint64_t lo = digit_values8(static_cast<std::uint32_t>(mid));
  const std::uint64_t hi = digit_values8(static_cast<std::uint32_t>(rest - mid * 100000000));
  // n = 1 + the position of the last nonzero digit of the tail (printf drops trailing zeros).
  const std::uint64_t last_word = hi != 0 ? hi : lo;
  const int last_base = hi != 0 ? 8 : 0;
  const int n = last_word != 0 ? 2 + last_base + (63 - __builtin_clzll(last_word)) / 8 : 1;
  return layout<12>(p, static_cast<char>('0' + lead), {lo + kAsciiZeros, hi + kAsciiZeros}, n, d.x);
}

// The two number formats as template arguments of the row writer (one branch per row, not per
// number).
using NonzeroWriter = char* (*)(char*, double) noexcept;

template <NumberFormat F>
constexpr NonzeroWriter kNonzeroWriter =
    F == NumberFormat::digits12 ? &write_nonzero_g12 : &write_nonzero;

// Zeros (a quarter of the time series: springs off, no ground reaction in flight) never reach
// the digit generation.
template <NumberFormat F>
[[gnu::always_inline]] inline char* put(char* p, double v) noexcept {
  if (v == 0.0) {
    *p = '0';
    return p + 1;
  }
  return kNonzeroWriter<F>(p, v);
}

template <NumberFormat F>
[[gnu::always_inline]] inline char* put_field(char* p, double v) noexcept {
  *p = ',';
  return put<F>(p + 1, v);
}

// A field already written: its value and its text ",…" at [begin, end).
struct Field {
  double value;
  char* begin;
  char* end;
};

template <NumberFormat F>
[[gnu::always_inline]] inline Field field(char* p, double v) noexcept {
  return {v, p, put_field<F>(p, v)};
}

// ",v", copied from `same` when v is the same double (same bits: 0 and −0 both print "0").
template <NumberFormat F>
[[gnu::always_inline]] inline char* put_field_like(char* p, double v, const Field& same) noexcept {
  if (std::bit_cast<std::uint64_t>(v) != std::bit_cast<std::uint64_t>(same.value))
    return put_field<F>(p, v);
  const auto n = static_cast<std::size_t>(same.end - same.begin);
  std::memmove(p, same.begin, n);
  return p + n;
}

char* put_text(char* p, std::string_view s) {
  std::memcpy(p, s.data(), s.size());
  return p + s.size();
}

template <NumberFormat F>
void append_row(fmt::memory_buffer& out, const Sample& s) {
  // Formats straight into the buffer: room for the longest row, then trimmed to what was written
  // (resize neither fills nor regrows once the capacity is there).
  const std::size_t start = out.size();
  out.resize(start + kMaxTimeseriesRowChars);
  char* const row = out.data() + start;
  char* p = put<F>(row, s.t);
  *p++ = ',';
  p = put_text(p, phase_name(s.phase));
  // The order of kColumnNames. Three columns usually repeat an earlier one (the foot height is y
  // in flight; without springs the actuator torques are the joint torques): when the value is
  // the same double, its text is copied instead of formatted again.
  for (int i = 0; i < 4; ++i) p = put_field<F>(p, s.q[i]);
  const Field y = field<F>(p, s.q[4]);
  p = y.end;
  for (int i = 0; i < 5; ++i) p = put_field<F>(p, s.qd[i]);
  p = put_field<F>(p, s.phi_b);
  p = put_field<F>(p, s.phi_c);
  p = put_field<F>(p, s.dphi_b);
  p = put_field<F>(p, s.dphi_c);
  p = put_field<F>(p, s.G.x);
  p = put_field<F>(p, s.G.y);
  p = put_field<F>(p, s.G.dx);
  p = put_field<F>(p, s.G.dy);
  p = put_field<F>(p, s.com_rise);
  p = put_field_like<F>(p, s.foot_rise, y);
  const Field gb = field<F>(p, s.Gamma_b);
  const Field gc = field<F>(gb.end, s.Gamma_c);
  p = gc.end;
  p = put_field<F>(p, s.Gamma_bs);
  p = put_field<F>(p, s.Gamma_cs);
  p = put_field_like<F>(p, s.Gamma_b_act, gb);
  p = put_field_like<F>(p, s.Gamma_c_act, gc);
  p = put_field<F>(p, s.R_x);
  p = put_field<F>(p, s.R_y);
  p = put_field<F>(p, s.T);
  p = put_field<F>(p, s.V);
  p = put_field<F>(p, s.V_s);
  p = put_field<F>(p, s.W);
  p = put_field<F>(p, s.P_b);
  p = put_field<F>(p, s.P_c);
  p = put_field<F>(p, s.H_G);
  *p++ = '\n';
  out.resize(start + static_cast<std::size_t>(p - row));
}

}  // namespace

char* write_number(char* p, double v) noexcept { return put<NumberFormat::round_trip>(p, v); }
char* write_number_g12(char* p, double v) noexcept { return put<NumberFormat::digits12>(p, v); }

std::string timeseries_header() {
  std::string h = "t_s,phase";
  for (const char* name : kColumnNames) {
    h += ',';
    h += name;
  }
  h += '\n';
  return h;
}

void append_timeseries_row(fmt::memory_buffer& out, const Sample& s, NumberFormat format) {
  if (format == NumberFormat::digits12)
    append_row<NumberFormat::digits12>(out, s);
  else
    append_row<NumberFormat::round_trip>(out, s);
}

std::string events_header() {
  return "event,t_s,phase_from,phase_to,alpha1_rad,alpha2_rad,alpha3_rad,y_m,dy_mps,phi_b_rad,"
         "phi_c_rad,y_G_m,dy_G_mps,com_rise_m,R_y_N,Gamma_b_Nm,Gamma_c_Nm,W_J\n";
}

// Shortest round trip: the event table is small, and the exact event values matter.
std::string events_csv(const std::vector<Event>& events) {
  constexpr NumberFormat F = NumberFormat::round_trip;
  std::string out = events_header();
  char line[512];
  for (const Event& e : events) {
    const Sample& s = e.after;
    out += e.name;
    char* p = line;
    p = put_field<F>(p, e.t);
    *p++ = ',';
    p = put_text(p, phase_name(e.from));
    *p++ = ',';
    p = put_text(p, phase_name(e.to));
    for (double v : {s.q[0], s.q[1], s.q[2], s.q[4], s.qd[4], s.phi_b, s.phi_c, s.G.y, s.G.dy,
                     s.com_rise, s.R_y, s.Gamma_b, s.Gamma_c, s.W})
      p = put_field<F>(p, v);
    *p++ = '\n';
    out.append(line, p);
  }
  return out;
}

}  // namespace jumpsim
