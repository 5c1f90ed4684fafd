// RunWriter: one run's output files, committed together with no stale outputs of another run.
#include "run_outputs.hpp"

#include <fmt/format.h>

#include <optional>
#include <string_view>
#include <system_error>

#include "atomic_file.hpp"
#include "csv_writer.hpp"
#include "json_text.hpp"
#include "sha256.hpp"
#include "summary_writer.hpp"

namespace jumpsim {

namespace fs = std::filesystem;

// RunWriter::Impl holds one, so it has a name (a type of the anonymous namespace in a member's
// type breaks a unity build: -Wsubobject-linkage).
namespace run_outputs_detail {

// An AtomicFile that counts and hashes the bytes written to it.
struct HashedFile {
  explicit HashedFile(fs::path target) : file(std::move(target)) {}
  void write(std::string_view b) {
    file.write(b);
    hash.update(b);
    bytes += b.size();
  }
  nlohmann::ordered_json entry() { return {{"bytes", bytes}, {"sha256", hash.hex()}}; }

  AtomicFile file;
  Sha256 hash;
  std::uint64_t bytes = 0;
};

}  // namespace run_outputs_detail
using run_outputs_detail::HashedFile;

namespace {

// Rows go into one 64 KiB piece at a time; each full piece goes to the temporary file.
constexpr std::size_t kPiece = std::size_t{1} << 16;

constexpr const char* kTimeseries = "timeseries.csv";
constexpr const char* kEvents = "events.csv";
constexpr const char* kSummary = "summary.json";
constexpr const char* kFigureDir = "figures";

// Removes dir/name if it exists; an existing file that cannot be removed is an IoError.
void remove_stale(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  fs::remove(dir / name, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw IoError(
        fmt::format("cannot remove the stale {}: {}", (dir / name).string(), ec.message()));
}

}  // namespace

std::vector<std::string> known_run_outputs() {
  // scripts/plot_run.py's FIGURES and ANIMATIONS, in any of its --format choices.
  static const char* const kFigures[] = {
      "fig4_stick",   "fig5_rise",    "fig6_velocity", "fig7_ground_reaction", "fig8_knee_angle",
      "fig9_torques", "fig10_energy", "joint_power",   "energy_balance"};
  std::vector<std::string> names{kTimeseries};
  for (const char* f : kFigures)
    for (const char* ext : {"png", "svg", "pdf"})
      names.push_back(fmt::format("{}/{}.{}", kFigureDir, f, ext));
  for (const char* ext : {"gif", "html", "mp4"})
    names.push_back(fmt::format("{}/jump.{}", kFigureDir, ext));
  return names;
}

struct RunWriter::Impl {
  std::optional<HashedFile> ts;
  fmt::memory_buffer buf;
  bool committed = false;

  void write_piece() {
    ts->write(std::string_view(buf.data(), buf.size()));
    buf.clear();
  }
};

RunWriter::RunWriter(fs::path dir, bool with_timeseries, bool with_feet)
    : dir_(std::move(dir)), impl_(std::make_unique<Impl>()) {
  ensure_output_dir(dir_);
  if (!with_timeseries) return;
  impl_->ts.emplace(dir_ / kTimeseries);
  impl_->buf.reserve(kPiece + 1024);
  std::string h = timeseries_header();
  if (with_feet) {
    h.pop_back();  // its '\n'
    for (const char* c : kFeetColumnNames) h += std::string(",") + c;
    h += '\n';
  }
  impl_->buf.append(h.data(), h.data() + h.size());
}

RunWriter::~RunWriter() = default;

SampleSink RunWriter::sink() {
  if (!impl_->ts) return {};
  return [impl = impl_.get()](const Sample& s) {
    append_timeseries_row(impl->buf, s);
    if (impl->buf.size() >= kPiece) impl->write_piece();
  };
}

FeetSampleSink RunWriter::feet_sink() {
  if (!impl_->ts) return {};
  return [impl = impl_.get()](const Sample& s, const FeetColumns& f) {
    append_timeseries_row(impl->buf, s);
    impl->buf.resize(impl->buf.size() - 1);  // its '\n': the feet columns follow
    impl->buf.push_back(',');
    impl->buf.append(f.phase.data(), f.phase.data() + f.phase.size());
    for (const double v :
         {f.beta, f.phi_a, f.dphi_a, f.Gamma_a, f.P_a, f.R_y_heel, f.R_y_toe, f.x_cop}) {
      impl->buf.push_back(',');
      append_number(impl->buf, v);
    }
    impl->buf.push_back('\n');
    if (impl->buf.size() >= kPiece) impl->write_piece();
  };
}

std::vector<std::string> RunWriter::files() const {
  std::vector<std::string> f;
  if (impl_->ts) f.emplace_back(kTimeseries);
  f.emplace_back(kEvents);
  f.emplace_back(kSummary);
  return f;
}

void RunWriter::commit(const Params& params, const Result& result) {
  if (impl_->committed)
    throw IoError(fmt::format("{}: the run's outputs are already committed", dir_.string()));
  HashedFile ev(dir_ / kEvents);
  ev.write(events_csv(result.events));
  nlohmann::ordered_json files = nlohmann::ordered_json::object();
  files[kEvents] = ev.entry();
  if (impl_->ts) {
    impl_->write_piece();
    files[kTimeseries] = impl_->ts->entry();
  }
  // "files" last: the keys before it keep the bytes they had without it.
  nlohmann::ordered_json j = summary_json(result, params);
  j["files"] = std::move(files);
  AtomicFile sj(dir_ / kSummary);
  sj.write(json_text(j));

  // One commit. Every flush (where a full disk shows) comes before anything in the directory
  // changes. Then the old summary.json goes first: it is the mark of a complete set, so a crash
  // in what follows leaves files with no summary (plainly incomplete), never a summary beside
  // files it does not describe. Then the stale outputs go, the data files are renamed over their
  // targets, and summary.json comes last.
  if (impl_->ts) impl_->ts->file.flush();
  ev.file.flush();
  sj.flush();
  remove_stale(dir_, kSummary);
  for (const std::string& name : known_run_outputs())
    if (!(impl_->ts && name == kTimeseries)) remove_stale(dir_, name);
  std::error_code ec;
  if (fs::is_directory(dir_ / kFigureDir, ec) && fs::is_empty(dir_ / kFigureDir, ec))
    fs::remove(dir_ / kFigureDir, ec);
  if (impl_->ts) impl_->ts->file.commit();
  ev.file.commit();
  sj.commit();
  impl_->committed = true;
}

}  // namespace jumpsim
