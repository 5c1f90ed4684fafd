#include "csv_writer.hpp"

#include <fmt/compile.h>

namespace jumpsim {

namespace {

struct Column {
  const char* name;
  double (*get)(const Sample&);
};

// Every numeric column of timeseries.csv, after t_s and phase.
const Column kColumns[] = {
    {"alpha1_rad", [](const Sample& s) { return s.q[0]; }},
    {"alpha2_rad", [](const Sample& s) { return s.q[1]; }},
    {"alpha3_rad", [](const Sample& s) { return s.q[2]; }},
    {"x_m", [](const Sample& s) { return s.q[3]; }},
    {"y_m", [](const Sample& s) { return s.q[4]; }},
    {"dalpha1_radps", [](const Sample& s) { return s.qd[0]; }},
    {"dalpha2_radps", [](const Sample& s) { return s.qd[1]; }},
    {"dalpha3_radps", [](const Sample& s) { return s.qd[2]; }},
    {"dx_mps", [](const Sample& s) { return s.qd[3]; }},
    {"dy_mps", [](const Sample& s) { return s.qd[4]; }},
    {"phi_b_rad", [](const Sample& s) { return s.phi_b; }},
    {"phi_c_rad", [](const Sample& s) { return s.phi_c; }},
    {"dphi_b_radps", [](const Sample& s) { return s.dphi_b; }},
    {"dphi_c_radps", [](const Sample& s) { return s.dphi_c; }},
    {"x_G_m", [](const Sample& s) { return s.G.x; }},
    {"y_G_m", [](const Sample& s) { return s.G.y; }},
    {"dx_G_mps", [](const Sample& s) { return s.G.dx; }},
    {"dy_G_mps", [](const Sample& s) { return s.G.dy; }},
    {"com_rise_m", [](const Sample& s) { return s.com_rise; }},
    {"foot_rise_m", [](const Sample& s) { return s.foot_rise; }},
    {"Gamma_b_Nm", [](const Sample& s) { return s.Gamma_b; }},
    {"Gamma_c_Nm", [](const Sample& s) { return s.Gamma_c; }},
    {"Gamma_bs_Nm", [](const Sample& s) { return s.Gamma_bs; }},
    {"Gamma_cs_Nm", [](const Sample& s) { return s.Gamma_cs; }},
    {"Gamma_b_act_Nm", [](const Sample& s) { return s.Gamma_b_act; }},
    {"Gamma_c_act_Nm", [](const Sample& s) { return s.Gamma_c_act; }},
    {"R_x_N", [](const Sample& s) { return s.R_x; }},
    {"R_y_N", [](const Sample& s) { return s.R_y; }},
    {"T_J", [](const Sample& s) { return s.T; }},
    {"V_J", [](const Sample& s) { return s.V; }},
    {"V_s_J", [](const Sample& s) { return s.V_s; }},
    {"W_J", [](const Sample& s) { return s.W; }},
    {"P_b_W", [](const Sample& s) { return s.P_b; }},
    {"P_c_W", [](const Sample& s) { return s.P_c; }},
    {"H_G_kgm2ps", [](const Sample& s) { return s.H_G; }},
};

// −0 prints as "-0"; write it as 0 so that equal values always look equal.
double tidy(double v) { return v == 0.0 ? 0.0 : v; }

}  // namespace

std::string timeseries_header() {
  std::string h = "t_s,phase";
  for (const Column& c : kColumns) {
    h += ',';
    h += c.name;
  }
  h += '\n';
  return h;
}

void append_timeseries_row(fmt::memory_buffer& out, const Sample& s) {
  auto it = fmt::appender(out);  // writes straight into the buffer (no intermediate copy)
  // Compiled format strings: the hot loop formats ~37 numbers a row without parsing a pattern.
  it = fmt::format_to(it, FMT_COMPILE("{},{}"), tidy(s.t), phase_name(s.phase));
  for (const Column& c : kColumns) it = fmt::format_to(it, FMT_COMPILE(",{}"), tidy(c.get(s)));
  *it++ = '\n';
}

std::string events_header() {
  return "event,t_s,phase_from,phase_to,alpha1_rad,alpha2_rad,alpha3_rad,y_m,dy_mps,phi_b_rad,"
         "phi_c_rad,y_G_m,dy_G_mps,com_rise_m,R_y_N,Gamma_b_Nm,Gamma_c_Nm,W_J\n";
}

std::string events_csv(const std::vector<Event>& events) {
  fmt::memory_buffer out;
  auto it = fmt::appender(out);
  const std::string h = events_header();
  out.append(h.data(), h.data() + h.size());
  for (const Event& e : events) {
    const Sample& s = e.after;
    it = fmt::format_to(it, "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", e.name,
                        tidy(e.t), phase_name(e.from), phase_name(e.to), tidy(s.q[0]), tidy(s.q[1]),
                        tidy(s.q[2]), tidy(s.q[4]), tidy(s.qd[4]), tidy(s.phi_b), tidy(s.phi_c),
                        tidy(s.G.y), tidy(s.G.dy), tidy(s.com_rise), tidy(s.R_y), tidy(s.Gamma_b),
                        tidy(s.Gamma_c), tidy(s.W));
  }
  return fmt::to_string(out);
}

}  // namespace jumpsim
