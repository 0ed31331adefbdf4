// `atmosphere-render sweep SPEC.json -o DIR`: renders a parameter sweep
// (docs/sweeps.md): every point of the spec (or of one shard of it) with one
// backend object, so the GPU backend's one GL context and renderer serve the
// whole sweep; one image per point and format, a record per point, the
// manifests and a contact sheet. Resumable (finished points are skipped, every
// file is written atomically), shardable (--shard K/N, then --merge), and a
// snapshot check of every point against stored goldens (--check, --update).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "atmosphere/image_io.h"
#include "atmosphere/text_input.h"
#include "backend.h"
#include "cli_common.h"
#include "commands.h"
#include "contact_sheet.h"
#include "progress_bar.h"
#include "render_setup.h"
#include "snapshot_check.h"
#include "sweep_manifest.h"
#include "sweep_measure.h"
#include "sweep_spec.h"

namespace atmosphere_render {
namespace {

namespace fs = std::filesystem;
using atmosphere::Error;
using atmosphere::Result;
using atmosphere::Status;

constexpr const char* kCommand = "sweep";
// The contact sheet shows at most this many points (a larger sheet is too big
// to look at; the manifest lists every point).
constexpr std::size_t kMaxSheetPoints = 2500;

struct SweepArgs {
  std::string spec;
  std::string output;
  std::string shard;
  bool dry_run = false;
  bool force = false;
  std::string check;
  bool update = false;
  std::string thresholds;
  std::vector<std::string> merge;
  int kill_after = -1;  // test only: SIGKILL after this many points (see the option)

  struct Entry {
    BackendInfo info;
    std::unique_ptr<Backend> backend;
  };
  // The backends with their default options: registered on a private app that
  // is never parsed (a sweep's spec, not flags, says how it renders).
  CLI::App defaults{"backend defaults"};
  std::vector<Entry> backends;
};

// Set by SIGINT or SIGTERM (Ctrl-C, a scheduler's time limit): the sweep stops
// after the point it is writing, so no file is left half-written.
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int signal) {
  g_stop_signal = signal;
  std::signal(signal, SIG_DFL);  // a second one stops at once
}

Result<ShardChoice> parse_shard(const std::string& text) {
  const std::string valid = "; valid: K/N with integers 1 <= K <= N, e.g. --shard 2/4";
  const std::size_t slash = text.find('/');
  const std::string k = text.substr(0, slash);
  const std::string n = slash == std::string::npos ? "" : text.substr(slash + 1);
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 7 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (!digits(k) || !digits(n)) return Error{"--shard: '" + text + "' is not a shard" + valid};
  ShardChoice shard{std::stoi(k), std::stoi(n)};
  if (shard.index < 1 || shard.count < 1 || shard.index > shard.count) {
    return Error{"--shard: '" + text + "' is out of range" + valid};
  }
  return shard;
}

// The positions in the render order that shard K of N renders: the K-th of N
// contiguous blocks (sizes differ by at most one), so each shard keeps the
// order's few rebuilds.
void shard_range(std::size_t points, const ShardChoice& shard, std::size_t* begin,
                 std::size_t* end) {
  *begin = points * static_cast<std::size_t>(shard.index - 1) / shard.count;
  *end = points * static_cast<std::size_t>(shard.index) / shard.count;
}

std::string parameters_text(const nlohmann::ordered_json& parameters) {
  std::string out;
  for (auto it = parameters.begin(); it != parameters.end(); ++it) {
    out +=
        (out.empty() ? "" : " ") + it.key() + "=" + value_text(nlohmann::json::parse(it->dump()));
  }
  return out;
}

Status write_text(const std::string& path, const std::string& text) {
  return atmosphere::write_file_atomically(path,
                                           std::vector<std::uint8_t>(text.begin(), text.end()));
}

// The directory's sweep state (sweep.json): which spec its files belong to.
// A different spec is refused unless --force.
// The state is the spec's path, its hash and the number of points: 1 MiB holds
// any (a path is at most 4 KiB); a larger or unreadable one is another spec's.
constexpr std::size_t kMaxSweepStateBytes = std::size_t{1} << 20;

Status claim_directory(const std::string& dir, const SweepSpec& spec, bool force) {
  const std::string path = dir + "/sweep.json";
  std::error_code ec;
  if (fs::exists(path, ec)) {
    const Result<nlohmann::ordered_json> read =
        read_sweep_json(path, "sweep state", kMaxSweepStateBytes);
    const nlohmann::ordered_json state = read ? *read : nlohmann::ordered_json();
    const std::string hash =
        state.is_object() && state.contains("spec_hash") && state["spec_hash"].is_string()
            ? state["spec_hash"].get<std::string>()
            : "";
    if (hash == spec.hash) return Status::ok_status();
    if (!force) {
      const std::string other = !read ? read.message()
                                : state.is_object() && state.contains("spec")
                                    ? atmosphere::json_excerpt(state["spec"])
                                    : "?";
      return Error{"'" + dir + "' holds a sweep of another spec (" + other + ", hash " +
                   atmosphere::excerpt(hash) + "; this spec's hash is " + spec.hash +
                   "): its images would not be this spec's; use another -o DIR, or --force to "
                   "render this spec there (its points are then rendered afresh)"};
    }
  }
  nlohmann::json state = {
      {"spec", spec.path}, {"spec_hash", spec.hash}, {"points_total", spec.points.size()}};
  return write_text(path, state.dump(2) + "\n");
}

// Removes the temporary files a killed run left (a write is a temporary file
// renamed into place; kill -9 between the two leaves the temporary). Only
// those of this run's own files: a shard running beside it in the same
// directory keeps its own.
void remove_stale_temporaries(const std::string& dir, const std::set<std::string>& files) {
  for (const std::string& sub : {std::string(), std::string("/points")}) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir + sub, ec)) {
      const std::string name = entry.path().filename().string();
      const std::size_t tmp = name.rfind(".tmp-");
      if (name.empty() || name[0] != '.' || tmp == std::string::npos) continue;
      if (files.count(name.substr(1, tmp - 1)) == 0) continue;
      fs::remove(entry.path(), ec);
    }
  }
}

// The contact sheet of `records` over the spec's points (in the spec's order),
// its PNGs read from `dir`.
Status write_contact_sheet(const std::string& path, const std::string& dir, const SweepSpec& spec,
                           const std::vector<PointRecord>& records) {
  std::vector<const PointRecord*> by_index(spec.points.size(), nullptr);
  for (const PointRecord& r : records) {
    if (r.index < by_index.size()) by_index[r.index] = &r;
  }
  const std::size_t shown = std::min(spec.points.size(), kMaxSheetPoints);
  std::vector<ContactSheetCell> cells(shown);
  for (std::size_t i = 0; i < shown; ++i) {
    const SweepPoint& point = spec.points[i];
    ContactSheetCell& cell = cells[i];
    cell.label.push_back(std::to_string(point.index));
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      const nlohmann::json& v = spec.axes[a].values[point.value_index[a]];
      cell.label.push_back(
          spec.axes[a].label + "=" +
          (v.is_structured() ? "v" + std::to_string(point.value_index[a]) : value_text(v)));
    }
    if (by_index[i] == nullptr) {
      cell.label[0] += " (missing)";
      continue;
    }
    const auto png = by_index[i]->files.find("png");
    if (png == by_index[i]->files.end()) continue;
    auto image = atmosphere::read_png(dir + "/" + png->second);
    if (!image) return Error{"contact sheet: " + image.message()};
    cell.image = std::move(image).value();
  }
  int columns = spec.sheet_columns;
  if (columns == 0) {
    columns = !spec.zip && !spec.axes.empty()
                  ? static_cast<int>(spec.axes.back().values.size())
                  : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(shown))));
  }
  return atmosphere::write_png(path, make_contact_sheet(cells, columns, spec.thumbnail_size));
}

// The manifests of `records` into `dir`: manifest.json/.csv and the contact
// sheet, or a shard's manifest-shard-K-of-N.json/.csv.
Status write_manifests(const std::string& dir, const SweepSpec& spec,
                       std::vector<PointRecord> records, const std::optional<ShardChoice>& shard,
                       const std::vector<std::size_t>& scope, std::string* written) {
  std::sort(records.begin(), records.end(),
            [](const PointRecord& a, const PointRecord& b) { return a.index < b.index; });
  std::set<std::size_t> have;
  for (const PointRecord& r : records) have.insert(r.index);
  std::vector<std::size_t> missing;
  for (std::size_t i : scope) {
    if (have.count(i) == 0) missing.push_back(i);
  }
  std::sort(missing.begin(), missing.end());
  const std::string stem = shard ? dir + "/manifest-shard-" + std::to_string(shard->index) +
                                       "-of-" + std::to_string(shard->count)
                                 : dir + "/manifest";
  if (Status s = write_text(stem + ".json", manifest_json(spec, records, shard, missing)); !s) {
    return s;
  }
  if (Status s = write_text(stem + ".csv", manifest_csv(spec, records)); !s) return s;
  *written = stem + ".json, " + stem + ".csv";
  if (!shard) {
    if (Status s = write_contact_sheet(dir + "/contact-sheet.png", dir, spec, records); !s) {
      return s;
    }
    *written += ", " + dir + "/contact-sheet.png";
  }
  return Status::ok_status();
}

std::string rebuilds_text(const std::vector<PointRecord>& records) {
  const bool tables = std::any_of(records.begin(), records.end(),
                                  [](const PointRecord& r) { return r.rebuilds.has_value(); });
  if (!records.empty() && !tables) return "nothing (the backend has no tables)";
  const RebuildTotals t = total_rebuilds(records);
  return "transmittance " + std::to_string(t.transmittance) + ", multiple scattering " +
         std::to_string(t.multiple_scattering) + ", colour fit " + std::to_string(t.colour_fit) +
         ", sky view " + std::to_string(t.sky_view) + ", aerial volume " +
         std::to_string(t.aerial_volume) + ", programs " + std::to_string(t.programs);
}

// `sweep SPEC --merge DIR... [-o OUT]`.
int run_merge(const SweepArgs& args, const SweepSpec& spec) {
  const std::string out = args.output.empty() ? args.merge.front() : args.output;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return runtime_error(kCommand, "cannot create '" + out + "': " + ec.message());
  std::vector<PointRecord> records;
  std::set<std::size_t> have;
  int parts = 0;
  // A record found in `dir`, its files rebased to `out`.
  const auto take = [&](PointRecord r, const std::string& dir) {
    if (r.index >= spec.points.size() || spec.points[r.index].name != r.name ||
        have.count(r.index) > 0) {
      return;
    }
    for (auto& [format, file] : r.files) {
      if (!fs::exists(dir + "/" + file, ec)) return;
      file = fs::relative(fs::absolute(dir + "/" + file), fs::absolute(out), ec).string();
    }
    have.insert(r.index);
    records.push_back(std::move(r));
  };
  for (const std::string& dir : args.merge) {
    if (!fs::is_directory(dir, ec)) {
      return usage_error(kCommand, "--merge: '" + dir + "' is not a directory");
    }
    std::vector<std::string> manifests;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if ((name.rfind("manifest-shard-", 0) == 0 || name == "manifest.json") &&
          entry.path().extension() == ".json") {
        manifests.push_back(entry.path().string());
      }
    }
    std::sort(manifests.begin(), manifests.end());
    for (const std::string& path : manifests) {
      std::string hash;
      auto part = read_manifest(path, &hash);
      if (!part) {
        std::cerr << "atmosphere-render sweep: warning: " << part.message() << "; skipped\n";
        continue;
      }
      if (hash != spec.hash) {
        std::cerr << "atmosphere-render sweep: warning: '" << path << "' is of another spec (hash "
                  << hash << ", this spec's " << spec.hash << "); skipped\n";
        continue;
      }
      ++parts;
      std::vector<PointRecord> part_records = std::move(part).value();
      for (PointRecord& r : part_records) take(std::move(r), dir);
    }
    // Points whose shard did not write its manifest part (killed) are still
    // done if their record and files are there.
    for (const SweepPoint& point : spec.points) {
      if (have.count(point.index) > 0) continue;
      if (auto r = done_record(dir, point.name, spec.hash, spec.formats)) take(std::move(*r), dir);
    }
  }
  std::vector<std::size_t> scope(spec.points.size());
  for (std::size_t i = 0; i < scope.size(); ++i) scope[i] = i;
  std::string written;
  if (Status s = write_manifests(out, spec, records, std::nullopt, scope, &written); !s) {
    return runtime_error(kCommand, s.message());
  }
  std::cout << "sweep: merged " << records.size() << " of " << spec.points.size() << " points from "
            << args.merge.size() << " directories (" << parts << " manifest parts) into " << written
            << "; rebuilt: " << rebuilds_text(records) << "\n";
  if (records.size() < spec.points.size()) {
    std::cerr << "atmosphere-render sweep: error: " << spec.points.size() - records.size()
              << " points are missing (render their shards, then merge again):";
    std::size_t listed = 0;
    for (const SweepPoint& p : spec.points) {
      if (have.count(p.index) > 0) continue;
      if (listed++ == 20) {
        std::cerr << " ...";
        break;
      }
      std::cerr << " " << p.name;
    }
    std::cerr << "\n";
    return kExitFailure;
  }
  return kExitOk;
}

int run_sweep(CLI::App& app, SweepArgs& args) {
  const auto usage = [](const std::string& message) { return usage_error(kCommand, message); };

  // The flags, before the spec is read.
  const bool merging = !args.merge.empty();
  if (merging) {
    for (const char* flag : {"--shard", "--check", "--update", "--dry-run", "--thresholds"}) {
      if (app.count(flag) > 0) {
        return usage(std::string("--merge combines the shards' manifests; ") + flag +
                     " cannot be combined with it");
      }
    }
  }
  if (args.update && args.check.empty()) {
    return usage("--update rewrites the goldens of --check GOLDEN_DIR: give --check too");
  }
  if (app.count("--thresholds") > 0 && args.check.empty()) {
    return usage("--thresholds are the limits of --check GOLDEN_DIR: give --check too");
  }
  if (args.output.empty() && !args.dry_run && !merging) {
    return usage("-o DIR is required: the directory the images, records and manifests go to");
  }
  std::optional<ShardChoice> shard;
  if (app.count("--shard") > 0) {
    auto parsed = parse_shard(args.shard);
    if (!parsed) return usage(parsed.message());
    shard = *parsed;
  }

  // The spec, every point checked.
  std::vector<std::string> names;
  for (const SweepArgs::Entry& e : args.backends) names.push_back(e.info.name);
  const FindBackend find = [&args](const std::string& name) -> Backend* {
    for (SweepArgs::Entry& e : args.backends) {
      if (e.info.name == name) return e.backend.get();
    }
    return nullptr;
  };
  auto loaded = load_sweep_spec(args.spec, find, names);
  if (!loaded) {
    std::cerr << loaded.message() << "\n";
    return usage("the sweep spec is invalid (above); nothing was rendered");
  }
  const SweepSpec& spec = *loaded;

  // The check's thresholds: the spec's, then --thresholds over them.
  SnapshotThresholds thresholds;
  {
    Result<SnapshotThresholds> t = thresholds;
    if (spec.check_thresholds.is_string()) {
      t = parse_snapshot_thresholds(spec.check_thresholds.get<std::string>());
    } else if (spec.check_thresholds.is_object()) {
      t = parse_snapshot_thresholds_json(spec.check_thresholds, "check.thresholds");
    }
    if (!t) return usage(args.spec + ": check.thresholds: " + t.message());
    thresholds = *t;
    if (app.count("--thresholds") > 0) {
      t = parse_snapshot_thresholds(args.thresholds, thresholds);
      if (!t) return usage("--thresholds: " + t.message());
      thresholds = *t;
    }
  }

  if (merging) return run_merge(args, spec);
  // As `render` notes: a GL fog mode acts on scene points only.
  const atmosphere::AtmosphereParams& first = spec.atmospheres.front();
  if (first.fog && first.fog->mode != atmosphere::FogMode::kMedium &&
      spec.points.front().settings.scene.kind == RenderScene::Kind::kNone) {
    std::cerr << "note: a GL fog mode (linear, exp, exp2) acts on scene points only, not on the "
                 "sky; add \"scene\": \"demo\" to see it\n";
  }

  // This run's points: the shard's block of the render order.
  std::size_t begin = 0, end = spec.render_order.size();
  if (shard) shard_range(spec.render_order.size(), *shard, &begin, &end);
  std::vector<std::size_t> scope(spec.render_order.begin() + static_cast<std::ptrdiff_t>(begin),
                                 spec.render_order.begin() + static_cast<std::ptrdiff_t>(end));
  const std::string& dir = args.output;
  const bool checking = !args.check.empty();

  if (args.dry_run) {
    std::cout << args.spec << ": " << spec.points.size() << " points ("
              << (spec.zip ? "zip" : "product") << " of " << spec.axes.size() << " axes";
    for (const SweepAxis& a : spec.axes) std::cout << "; " << a.field << ": " << a.values.size();
    std::cout << "), backend " << spec.backend << ", outputs " << join(spec.formats)
              << ", spec hash " << spec.hash << "\n";
    if (shard) {
      std::cout << "shard " << shard->index << "/" << shard->count << ": " << scope.size()
                << " points (render positions " << begin << ".." << (end == begin ? begin : end - 1)
                << ")\n";
    }
    std::cout << "in render order (index name parameters" << (dir.empty() ? "" : " [done]")
              << "):\n";
    std::size_t done = 0;
    for (std::size_t p : scope) {
      const SweepPoint& point = spec.points[p];
      const bool is_done =
          !dir.empty() && done_record(dir, point.name, spec.hash, spec.formats).has_value();
      done += is_done ? 1 : 0;
      std::cout << point.index << " " << point.name << " " << parameters_text(point.parameters)
                << (is_done ? " [done]" : "") << "\n";
    }
    if (!dir.empty()) std::cout << done << " of " << scope.size() << " are done in " << dir << "\n";
    return kExitOk;
  }

  // The directory.
  std::error_code ec;
  fs::create_directories(dir + "/points", ec);
  if (ec) return runtime_error(kCommand, "cannot create '" + dir + "/points': " + ec.message());
  if (Status s = claim_directory(dir, spec, args.force); !s) return usage(s.message());
  {
    std::set<std::string> files;
    for (std::size_t p : scope) {
      for (const std::string& f : spec.formats) files.insert(spec.points[p].name + "." + f);
      files.insert(spec.points[p].name + ".json");
    }
    remove_stale_temporaries(dir, files);
  }

  // What is done already (a check renders everything: it is about what this
  // build renders now).
  std::vector<PointRecord> records;
  std::vector<std::size_t> todo;
  for (std::size_t p : scope) {
    std::optional<PointRecord> r;
    if (!checking) r = done_record(dir, spec.points[p].name, spec.hash, spec.formats);
    if (r) {
      records.push_back(std::move(*r));
    } else {
      todo.push_back(p);
    }
  }
  const std::size_t skipped = records.size();
  if (skipped > 0) {
    std::cerr << "sweep: " << skipped << " of " << scope.size() << " points are done in " << dir
              << " (skipped)\n";
  }

  Backend* backend = find(spec.backend);
  g_stop_signal = 0;
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::vector<SnapshotOutcome> outcomes;
  int rendered_count = 0;
  const auto started = std::chrono::steady_clock::now();
  std::string failure;
  {
    ProgressBar bar(
        "sweep",
        scope.empty() ? 0.0 : static_cast<double>(skipped) / static_cast<double>(scope.size()));
    for (std::size_t t = 0; t < todo.size() && g_stop_signal == 0; ++t) {
      const SweepPoint& point = spec.points[todo[t]];
      auto prepared = prepare_render(point.settings, SettingNames::kFields, *backend);
      if (!prepared) {
        failure = point.name + ": " + prepared.message();
        break;
      }
      const double done_before = static_cast<double>(skipped + t);
      const std::string detail =
          std::to_string(skipped + t + 1) + "/" + std::to_string(scope.size());
      prepared->options.progress = [&](double f) {
        bar.update((done_before + f) / static_cast<double>(scope.size()), detail);
      };
      const auto t0 = std::chrono::steady_clock::now();
      auto out =
          backend->render(spec.atmospheres[point.atmosphere], prepared->view, prepared->options);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!out) {
        failure = point.name + ": backend " + spec.backend + ": " + out.message();
        break;
      }
      PointRecord record;
      record.index = point.index;
      record.name = point.name;
      record.spec_hash = spec.hash;
      record.parameters = point.parameters;
      record.measures = measure_image(out->image, prepared->view);
      record.render_s = seconds;
      record.rebuilds = out->rebuilds;
      // The images, then the record: the record's existence says the point is done.
      Status written;
      for (const std::string& format : spec.formats) {
        const std::string file = point.name + "." + format;
        const std::string path = dir + "/" + file;
        written = format == "png" && out->srgb8
                      ? atmosphere::write_png(path, *out->srgb8)
                      : atmosphere::write_image(path, out->image, prepared->options.exposure);
        if (!written) break;
        record.files[format] = file;
        // Test only (--test-kill-after): a real kill -9 between a point's files.
        if (args.kill_after >= 0 && rendered_count == args.kill_after) std::raise(SIGKILL);
      }
      if (written) {
        written = write_text(record_path(dir, point.name), record_to_json(record).dump(2) + "\n");
      }
      if (!written) {
        failure = written.message();
        break;
      }
      if (checking) {
        const std::string golden = args.check + "/" + point.name + "." + spec.golden_format;
        if (args.update) {
          if (Status s = update_snapshot(out->image, golden, prepared->options.exposure); !s) {
            failure = "--update: " + s.message();
            break;
          }
        } else {
          outcomes.push_back(check_snapshot(point.name, out->image, golden, thresholds, true,
                                            prepared->options.exposure));
        }
      }
      records.push_back(std::move(record));
      ++rendered_count;
      bar.update(static_cast<double>(skipped + t + 1) / static_cast<double>(scope.size()), detail);
    }
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  // The manifests of what is done, also after a failure or an interruption.
  std::string manifests;
  if (Status s = write_manifests(dir, spec, records, shard, scope, &manifests); !s) {
    return runtime_error(kCommand, s.message());
  }
  char timing[32];
  std::snprintf(timing, sizeof timing, "%.2f s", seconds);
  std::cout << "sweep: " << records.size() << " of " << scope.size() << " points in " << dir
            << " (rendered " << rendered_count << ", skipped " << skipped << " done), " << timing
            << "; rebuilt: " << rebuilds_text(records) << "; " << manifests << "\n";
  if (!failure.empty()) return runtime_error(kCommand, failure);
  if (g_stop_signal != 0) {
    std::cerr << "atmosphere-render sweep: interrupted after " << rendered_count
              << " points; run the same command again to render the remaining "
              << scope.size() - records.size() << "\n";
    return 128 + static_cast<int>(g_stop_signal);
  }
  if (checking && args.update) {
    std::cout << "sweep: updated " << rendered_count << " goldens in " << args.check << " ("
              << spec.golden_format << ")\n";
    return kExitOk;
  }
  if (checking) {
    const std::string stem = shard ? dir + "/check-report-shard-" + std::to_string(shard->index) +
                                         "-of-" + std::to_string(shard->count)
                                   : dir + "/check-report";
    const std::string text = snapshot_report_text(outcomes, thresholds);
    if (Status s = write_text(stem + ".txt", text); !s) return runtime_error(kCommand, s.message());
    if (Status s = write_text(stem + ".json", snapshot_report_json(outcomes, thresholds)); !s) {
      return runtime_error(kCommand, s.message());
    }
    std::cout << text << "sweep: check report: " << stem << ".txt, " << stem << ".json\n";
    return snapshot_exit_code(outcomes);
  }
  return kExitOk;
}

}  // namespace

Command add_sweep_command(CLI::App& parent) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* app = parent.add_subcommand(
      "sweep",
      "Render a parameter sweep (docs/sweeps.md): one image per point of SPEC.json, a manifest "
      "and a contact sheet; resumable, shardable, and a snapshot check against goldens");
  for (const BackendInfo& info : registered_backends()) {
    args->backends.push_back({info, info.create()});
    args->backends.back().backend->add_options(args->defaults);
  }
  app->add_option("spec", args->spec, "The sweep spec (JSON; docs/sweeps.md)")->required();
  app->add_option("-o,--output", args->output,
                  "Output directory: the images, points/ (a record per finished point), "
                  "manifest.json, manifest.csv, contact-sheet.png (with --merge: where the merged "
                  "manifest goes; default: the first DIR)");
  app->add_option("--shard", args->shard,
                  "K/N: render only the K-th of N contiguous blocks of the render order, and "
                  "write manifest-shard-K-of-N.json/.csv (merge them with --merge)");
  app->add_flag("--dry-run", args->dry_run,
                "List the points (index, name, parameters) in render order; write nothing");
  app->add_flag("--force", args->force,
                "Render into a directory that holds a sweep of another spec (its points are "
                "rendered afresh)");
  app->add_option("--merge", args->merge,
                  "DIR...: merge the shards' manifests found in these directories into one "
                  "manifest and contact sheet (-o, default the first DIR); exit 1 if points are "
                  "missing")
      ->expected(1, -1);
  const std::string check_group = "Snapshot check";
  app->add_option("--check", args->check,
                  "GOLDEN_DIR: compare every point's image with GOLDEN_DIR/NAME.<golden_format> "
                  "(the spec's check section; default pfm); report check-report.txt/.json in "
                  "the output directory; exit 3 if any differs")
      ->group(check_group);
  app->add_flag("--update", args->update,
                "With --check: write (or overwrite) the goldens instead of comparing")
      ->group(check_group);
  app->add_option("--thresholds", args->thresholds,
                  "With --check: key=value[,...] over the spec's check thresholds: mean, p99 "
                  "(relative luminance error, a fraction or N%), mean_de, p99_de (CIEDE2000), "
                  "alpha_mismatches")
      ->group(check_group);
  // For the resume test: a real SIGKILL of the process after N points were
  // rendered in this run, between the (N+1)-th point's first file and its
  // record. Hidden: not for users.
  app->add_option("--test-kill-after", args->kill_after)->group("");
  return Command{app, [app, args] { return run_sweep(*app, *args); }};
}

}  // namespace atmosphere_render
