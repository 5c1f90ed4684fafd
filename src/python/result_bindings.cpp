// jumpsim._jumpsim: one jump (run) and its Result: the time series as rows of doubles shown to
// numpy without a copy, the events, the summary, the CLI's files (write) and pickling.
//
// A run's time series is kept as rows of doubles in one C++ buffer (kRowDoubles per sample, in the
// column order of timeseries.csv, io/timeseries_columns.hpp; the phase's slot holds an int64),
// which Result.timeseries shows as a read-only numpy structured array without a copy (the array's
// base is a capsule that shares the buffer). Result.write() writes the CLI's files through the io
// layer's RunWriter, so the bytes are those of `jumpsim run`.
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "common.hpp"
#include "config.hpp"
#include "config_writer.hpp"
#include "csv_writer.hpp"
#include "metrics.hpp"
#include "results_csv.hpp"
#include "run_outputs.hpp"
#include "summary_writer.hpp"
#include "timeseries_columns.hpp"

namespace jumpsim::python {

namespace {

// ---------------------------------------------------------------------------------------------
// Time-series rows

// t, phase, then the numeric columns of timeseries.csv (timeseries_columns.hpp).
constexpr std::size_t kRowDoubles = 2 + kTimeseriesColumns.size();

void sample_to_row(const Sample& s, double* r) {
  r[0] = s.t;
  r[1] = std::bit_cast<double>(static_cast<std::int64_t>(s.phase));
  for (std::size_t i = 0; i < kTimeseriesColumns.size(); ++i)
    r[2 + i] = kTimeseriesColumns[i].get(s);
}

Sample row_to_sample(const double* r) {
  Sample s;
  s.t = r[0];
  s.phase = static_cast<Phase>(std::bit_cast<std::int64_t>(r[1]));
  for (std::size_t i = 0; i < kTimeseriesColumns.size(); ++i)
    kTimeseriesColumns[i].at(s) = r[2 + i];
  return s;
}

// The names of the row's fields: those of timeseries.csv's header.
std::vector<std::string> timeseries_columns() {
  std::vector<std::string> names = {kTimeColumn, kPhaseColumn};
  for (const TimeseriesColumn& c : kTimeseriesColumns) names.emplace_back(c.name);
  return names;
}

// ---------------------------------------------------------------------------------------------
// Result

using Rows = std::vector<double>;

struct PyResult {
  Params params;
  Result result;
  std::shared_ptr<const Rows> rows;  // null without a time series
};

// A plain byte serialisation of a Result (pickle). Not a file format: the same build reads it.
class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    out += s;
  }
  void put_sample(const Sample& s) {
    double r[kRowDoubles];
    sample_to_row(s, r);
    out.append(reinterpret_cast<const char*>(r), sizeof(r));
  }
  std::string out;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, in_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s(in_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  Sample get_sample() {
    double r[kRowDoubles];
    need(sizeof(r));
    std::memcpy(r, in_.data() + pos_, sizeof(r));
    pos_ += sizeof(r);
    return row_to_sample(r);
  }
  void need(std::size_t n) const {
    if (in_.size() - pos_ < n)
      throw std::invalid_argument("jumpsim.Result: truncated pickle state");
  }
  bool done() const { return pos_ == in_.size(); }

 private:
  std::string_view in_;
  std::size_t pos_ = 0;
};

constexpr std::uint32_t kPickleVersion = 1;

py::bytes result_state(const PyResult& r) {
  Writer w;
  w.put(kPickleVersion);
  w.put(static_cast<std::int32_t>(r.result.status));
  w.put_string(r.result.message);
  w.put<std::uint64_t>(r.result.warnings.size());
  for (const auto& s : r.result.warnings) w.put_string(s);
  w.put<std::uint64_t>(r.result.events.size());
  for (const Event& e : r.result.events) {
    w.put_string(e.name);
    w.put(e.t);
    w.put(static_cast<std::int32_t>(e.from));
    w.put(static_cast<std::int32_t>(e.to));
    w.put_sample(e.before);
    w.put_sample(e.after);
  }
  static_assert(std::is_trivially_copyable_v<Summary>);
  w.put(r.result.summary);
  w.put<std::uint8_t>(r.rows ? 1 : 0);
  if (r.rows) {
    w.put<std::uint64_t>(r.rows->size());
    w.out.append(reinterpret_cast<const char*>(r.rows->data()), r.rows->size() * sizeof(double));
  }
  return py::bytes(w.out);
}

Result result_from_state(Reader& rd, std::shared_ptr<const Rows>& rows) {
  if (rd.get<std::uint32_t>() != kPickleVersion)
    throw std::invalid_argument("jumpsim.Result: pickle state of another version");
  Result r;
  r.status = static_cast<Status>(rd.get<std::int32_t>());
  r.message = rd.get_string();
  const auto nw = rd.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < nw; ++i) r.warnings.push_back(rd.get_string());
  const auto ne = rd.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < ne; ++i) {
    Event e;
    e.name = rd.get_string();
    e.t = rd.get<double>();
    e.from = static_cast<Phase>(rd.get<std::int32_t>());
    e.to = static_cast<Phase>(rd.get<std::int32_t>());
    e.before = rd.get_sample();
    e.after = rd.get_sample();
    r.events.push_back(std::move(e));
  }
  r.summary = rd.get<Summary>();
  if (rd.get<std::uint8_t>()) {
    const auto n = rd.get<std::uint64_t>();
    if (n % kRowDoubles) throw std::invalid_argument("jumpsim.Result: bad time-series size");
    auto buf = std::make_shared<Rows>(n);
    for (std::uint64_t i = 0; i < n; ++i) (*buf)[i] = rd.get<double>();
    rows = std::move(buf);
  }
  if (!rd.done()) throw std::invalid_argument("jumpsim.Result: trailing pickle state");
  return r;
}

PyResult run_one(const Params& p, bool timeseries) {
  PyResult out;
  out.params = p;
  if (timeseries) {
    auto rows = std::make_shared<Rows>();
    const double expected = p.sim.t_end * p.sim.sample_rate + 64;
    if (expected > 0 && expected < 1e7)
      rows->reserve(static_cast<std::size_t>(expected) * kRowDoubles);
    Rows& buf = *rows;
    out.result = simulate(p, [&buf](const Sample& s) {
      const std::size_t n = buf.size();
      buf.resize(n + kRowDoubles);
      sample_to_row(s, buf.data() + n);
    });
    out.rows = std::move(rows);
  } else {
    out.result = simulate(p);
  }
  return out;
}

// The files of `jumpsim run` (timeseries.csv only when the run kept its time series), through the
// CLI's RunWriter: the kept rows go to its sink as the samples went during the run.
void write_outputs(const PyResult& r, const std::filesystem::path& dir) {
  RunWriter w(dir, r.rows != nullptr);
  if (r.rows) {
    const SampleSink sink = w.sink();
    const Rows& rows = *r.rows;
    for (std::size_t i = 0; i < rows.size(); i += kRowDoubles) sink(row_to_sample(rows.data() + i));
  }
  w.commit(r.params, r.result);
}

py::object timeseries_array(const PyResult& r) {
  if (!r.rows) return py::none();
  static const std::vector<std::string> names = timeseries_columns();
  py::list fnames, formats, offsets;
  for (std::size_t i = 0; i < names.size(); ++i) {
    fnames.append(names[i]);
    formats.append(i == 1 ? "<i8" : "<f8");
    offsets.append(i * sizeof(double));
  }
  py::dict spec;
  spec["names"] = fnames;
  spec["formats"] = formats;
  spec["offsets"] = offsets;
  spec["itemsize"] = kRowDoubles * sizeof(double);
  const py::dtype dt = py::dtype::from_args(spec);
  // The capsule holds one more owner of the rows: the array outlives the Result if it must.
  auto* owner = new std::shared_ptr<const Rows>(r.rows);
  py::capsule base(owner, [](void* p) { delete static_cast<std::shared_ptr<const Rows>*>(p); });
  const std::size_t n = r.rows->size() / kRowDoubles;
  py::array a(dt, {static_cast<py::ssize_t>(n)},
              {static_cast<py::ssize_t>(kRowDoubles * sizeof(double))}, r.rows->data(), base);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

// A field of events.csv as a number (an empty field is NaN), or nullopt for text.
std::optional<double> csv_double(const std::string& f) {
  if (f.empty()) return std::nan("");
  double v = 0;
  const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec != std::errc() || end != f.data() + f.size()) return std::nullopt;
  return v;
}

// events.csv as a structured array: the text of the io layer's writer read back (its numbers are
// shortest round trip, so they read back as the same doubles), a column of text where any of its
// fields is not a number.
py::object events_array(const PyResult& r) {
  std::istringstream in(events_csv(r.result.events));
  std::string record;
  read_csv_record(in, record);
  const std::vector<std::string> names = parse_csv_record(record);
  std::vector<std::vector<std::string>> rows;
  while (read_csv_record(in, record)) rows.push_back(parse_csv_record(record));
  std::vector<std::size_t> text_width(names.size(), 0);  // 0: a column of numbers
  for (const auto& row : rows) {
    if (row.size() != names.size()) throw std::logic_error("events.csv: a row of another width");
    for (std::size_t c = 0; c < row.size(); ++c)
      if (!csv_double(row[c]))
        text_width[c] = std::max({text_width[c], row[c].size(), std::size_t{1}});
  }
  py::list fields;
  for (std::size_t c = 0; c < names.size(); ++c)
    fields.append(py::make_tuple(
        names[c], text_width[c] ? py::str(fmt::format("U{}", text_width[c])) : py::str("<f8")));
  py::list items;
  for (const auto& row : rows) {
    py::tuple t(row.size());
    for (std::size_t c = 0; c < row.size(); ++c)
      t[c] =
          text_width[c] ? py::object(py::str(row[c])) : py::object(py::float_(*csv_double(row[c])));
    items.append(t);
  }
  py::module_ np = py::module_::import("numpy");
  return np.attr("array")(items, np.attr("dtype")(fields));
}

// results.csv's metric columns for this run: a forward jump's has the forward metrics too.
py::dict metrics_dict(const PyResult& r) {
  py::dict d;
  for (const Metric* m : metric_columns(forward_jump(r.params.control.forward)))
    d[py::str(m->name)] = m->get(r.result);
  return d;
}

}  // namespace

void bind_result(py::module_& m) {
  py::class_<PyResult>(m, "Result",
                       "The outcome of one jump (jumpsim.run): status, message, warnings,\n"
                       "summary (summary.json as a dict), metrics, events (events.csv as a numpy\n"
                       "structured array), timeseries (timeseries.csv as a read-only structured\n"
                       "array sharing the Result's buffer; None without a time series), config,\n"
                       "to_pandas(), write(dir). Pickles.")
      .def_property_readonly(
          "status", [](const PyResult& r) { return std::string(status_name(r.result.status)); })
      .def_property_readonly("ok", [](const PyResult& r) { return r.result.status == Status::ok; })
      .def_property_readonly("message", [](const PyResult& r) { return r.result.message; })
      .def_property_readonly("warnings", [](const PyResult& r) { return r.result.warnings; })
      .def_property_readonly("config", [](const PyResult& r) { return r.params; })
      .def_property_readonly(
          "summary",
          [](const PyResult& r) { return json_loads(summary_json_text(r.result, r.params)); })
      .def("summary_json", [](const PyResult& r) { return summary_json_text(r.result, r.params); })
      .def("events_csv", [](const PyResult& r) { return events_csv(r.result.events); })
      .def_property_readonly("metrics", &metrics_dict)
      .def_property_readonly("events", &events_array)
      .def_property_readonly("timeseries", &timeseries_array)
      .def_property_readonly("has_timeseries", [](const PyResult& r) { return bool(r.rows); })
      .def(
          "write",
          [](const PyResult& r, const std::filesystem::path& dir) {
            py::gil_scoped_release nogil;
            write_outputs(r, dir);
          },
          py::arg("dir"),
          "Writes timeseries.csv (when kept), events.csv and summary.json into `dir` (created\n"
          "if needed), byte for byte as `jumpsim run` (the CLI's RunWriter: summary.json last,\n"
          "with the sizes and SHA-256 of the others). Raises OSError.")
      .def(py::pickle(
          [](const PyResult& r) { return py::make_tuple(to_yaml(r.params), result_state(r)); },
          [](const py::tuple& t) {
            PyResult r;
            r.params = load_config_string(py::cast<std::string>(t[0]), "<pickle>");
            const std::string state = py::cast<std::string>(t[1]);
            Reader rd(state);
            r.result = result_from_state(rd, r.rows);
            return r;
          }));

  m.def(
      "run",
      [](const Params& p, bool timeseries) {
        py::gil_scoped_release nogil;
        return run_one(p, timeseries);
      },
      py::arg("config"), py::arg("timeseries") = true, "One jump (see jumpsim.run).");
  m.def(
      "_core_seconds",
      [](const Params& p, int repeats) {
        // The C++ core alone (simulate without a sink), for bench/python_bench.py.
        py::gil_scoped_release nogil;
        std::vector<double> out;
        for (int i = 0; i < repeats; ++i) {
          const auto t0 = std::chrono::steady_clock::now();
          const Result r = simulate(p);
          out.push_back(
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
          if (r.summary.steps < 0) out.back() = -1;  // keeps the run from being optimised away
        }
        return out;
      },
      py::arg("config"), py::arg("repeats") = 1,
      "The seconds of each of `repeats` simulate() calls in C++ (no time series, no Result).");
}

}  // namespace jumpsim::python
