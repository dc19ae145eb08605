#include "batch_command.h"

#include "batch_jobs.h"
#include "process_pool.h"
#include "sha256.h"

#include "r3d/core/diagnostics.h"
#include "r3d/core/error.h"
#include "r3d/core/progress.h"
#include "r3d/io/animation_io.h"
#include "r3d/io/atomic_file.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

namespace cli::batch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Record = nlohmann::ordered_json;  // results.jsonl's lines, keys in a readable order

constexpr const char* kVersion = "render3d 0.1.0";

// The inputs of a job: what it asks, the program's version and every file the scene read.
// Equal hashes mean the same image (outputs are deterministic).
std::string inputs_hash(const Job& job, const std::vector<std::string>& files) {
  std::string text = std::string(kVersion) + "\n" + job.request + "\n";
  for (const auto& f : files) text += f + "\n" + file_sha256_hex(f).value_or("missing") + "\n";
  return sha256_hex(text);
}

// A make rule as `render3d -d` writes it: "target: dep dep \\\n dep"; spaces escaped "\ ".
std::vector<std::string> read_deps(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::vector<std::string> words;
  std::string word;
  bool target_done = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\\' && i + 1 < text.size() && text[i + 1] != '\n') {
      word += text[++i];
    } else if (c == '\\' || c == ' ' || c == '\n' || c == '\t') {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else if (c == ':' && !target_done && i + 1 < text.size() && (text[i + 1] == ' ' || text[i + 1] == '\n')) {
      word.clear();  // the target
      target_done = true;
    } else if (c == '$' && i + 1 < text.size() && text[i + 1] == '$') {
      word += text[++i];
    } else {
      word += c;
    }
  }
  if (!word.empty()) words.push_back(word);
  for (auto& w : words) w = fs::absolute(w).lexically_normal().string();
  return words;
}

// The previous run's records by output (the last line for an output wins).
std::map<std::string, Record> read_previous(const std::string& path) {
  std::map<std::string, Record> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    try {
      Record j = Record::parse(line);
      if (!j.is_object() || !j.contains("output") || !j["output"].is_string()) continue;
      const std::string output = j["output"].get<std::string>();
      out[output] = std::move(j);
    } catch (const json::exception&) {
      // A line cut by an interrupted run: that job is rendered again.
    }
  }
  return out;
}

bool up_to_date(const Job& job, const Record& previous) {
  if (!previous.value("ok", false) || !previous.contains("files") || !previous["files"].is_array()) return false;
  const auto sha = file_sha256_hex(job.output_path);
  if (!sha || !previous.contains("sha256") || previous["sha256"] != *sha) return false;
  std::vector<std::string> files;
  for (const auto& f : previous["files"])
    if (f.is_string()) files.push_back(f);
  return previous.value("inputs", "") == inputs_hash(job, files);
}

// What a render printed: JSON diagnostics, ECHO lines, other text (CLI usage errors).
void read_output(const std::string& text, bool failed, Record& record) {
  Record diagnostics = Record::array(), echo = Record::array();
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line.rfind("ECHO:", 0) == 0) {
      echo.push_back(line);
      continue;
    }
    if (line[0] == '{') {
      try {
        Record d = Record::parse(line);
        if (d.is_object() && d.contains("severity")) {
          diagnostics.push_back(std::move(d));
          continue;
        }
      } catch (const json::exception&) {
      }
    }
    diagnostics.push_back(Record{{"file", nullptr}, {"line", 0}, {"column", 0},
                                 {"severity", failed ? "error" : "note"}, {"message", line}, {"notes", Record::array()}});
  }
  record["diagnostics"] = std::move(diagnostics);
  if (!echo.empty()) record["echo"] = std::move(echo);
}

std::string self_program() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw r3d::IoError("cannot find the render3d program (/proc/self/exe): " + ec.message());
  return p.string();
}

// A temporary folder for the runs' dependency files, removed with it.
struct TempFolder {
  std::string path;
  TempFolder() {
    const char* tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/render3d-batch-XXXXXX";
    if (!mkdtemp(templ.data())) throw r3d::IoError("cannot make a temporary folder in " + templ);
    path = templ;
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string first_error(const Record& record) {
  for (const auto& d : record["diagnostics"])
    if (d.value("severity", "") == "error") {
      std::string where;
      if (d["file"].is_string()) {
        where = d["file"].get<std::string>();
        if (d.value("line", 0) > 0) where += fmt::format(":{}:{}", d.value("line", 0), d.value("column", 0));
        where += ": ";
      }
      return where + d.value("message", "");
    }
  return "exit code " + std::to_string(record.value("exit_code", 1));
}

}  // namespace

void add_batch_options(CLI::App& cmd, BatchArgs& a) {
  cmd.add_option("jobs", a.input, "job file (JSON lines), or the scene with --animate")->required();
  cmd.add_option("-o,--output", a.out_dir, "folder of the outputs and results.jsonl")->required();
  cmd.add_option("--jobs", a.jobs, "N: render processes at once (0 = one per core)");
  cmd.add_option("--animate", a.animate, "N: render the scene's N frames, $t = i/N, as frame00000.png ...")
      ->check(CLI::Range(1, 100000));
  cmd.add_option("--assemble", a.assemble, "F.gif or F.png: the frames as one animation (in OUT; with --animate)");
  cmd.add_option("--fps", a.fps, "frames a second of --assemble (default 10)")->check(CLI::Range(0.1, 100.0));
  cmd.add_flag("--force", a.force, "render every job, even those whose output is up to date");
  cmd.add_flag("-q,--quiet", a.quiet, "no progress bar and no summary");
  // With --animate, the words left over are render options for every frame.
  cmd.allow_extras();
}

int run_batch(const BatchArgs& args) {
  if (args.animate == 0 && !args.render_options.empty())
    throw r3d::UsageError("unknown batch options " + fmt::format("'{}'", fmt::join(args.render_options, " ")) +
                          " (render options go in the job lines; with --animate they apply to every frame)");
  if (!args.assemble.empty() && args.animate == 0) throw r3d::UsageError("--assemble needs --animate");
  if (!args.assemble.empty() && !r3d::is_animation_path(args.assemble))
    throw r3d::UsageError("--assemble: '" + args.assemble + "': use .gif or .png (animated PNG)");
  std::error_code ec;
  fs::create_directories(args.out_dir, ec);
  if (!fs::is_directory(args.out_dir)) throw r3d::IoError("cannot make the output folder '" + args.out_dir + "'");

  const std::vector<Job> jobs = args.animate ? animation_jobs(args.input, args.animate, args.out_dir, args.render_options)
                                             : read_job_file(args.input, args.out_dir);
  const std::string results_path = (fs::path(args.out_dir) / "results.jsonl").string();
  const std::map<std::string, Record> previous = args.force ? std::map<std::string, Record>{} : read_previous(results_path);

  std::vector<Record> records(jobs.size());
  std::vector<std::size_t> to_run;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Job& job = jobs[i];
    if (!job.error.empty()) {
      records[i] = Record{{"output", job.output.empty() ? Record(nullptr) : Record(job.output)}, {"line", job.line},
                          {"ok", false}, {"sha256", nullptr}, {"seconds", 0.0},
                          {"diagnostics", Record::array({Record::parse(job.error)})}};
      continue;
    }
    if (const auto it = previous.find(job.output); it != previous.end() && up_to_date(job, it->second)) {
      records[i] = it->second;
      records[i]["skipped"] = true;
      continue;
    }
    fs::create_directories(fs::path(job.output_path).parent_path(), ec);
    to_run.push_back(i);
  }

  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const unsigned parallel = std::clamp<unsigned>(args.jobs ? args.jobs : cores, 1, std::max<std::size_t>(to_run.size(), 1));
  const unsigned threads = std::max(1u, cores / parallel);
  TempFolder deps_folder;
  std::vector<std::vector<std::string>> commands;
  for (std::size_t n = 0; n < to_run.size(); ++n) {
    const Job& job = jobs[to_run[n]];
    std::vector<std::string> words{"render", job.scene, "-o", job.output_path, "--diagnostics=json",
                                   "-d", deps_folder.path + "/" + std::to_string(n) + ".d"};
    words.insert(words.end(), job.args.begin(), job.args.end());
    if (!job.sets_threads) words.push_back("--threads=" + std::to_string(threads));
    commands.push_back(std::move(words));
  }

  // Each record is appended as its job ends, so that an interrupted batch keeps what it did.
  std::ofstream log(results_path, std::ios::app);
  r3d::Progress progress(!args.quiet, to_run.size(), "batch", "jobs");
  run_processes(self_program(), commands, parallel, [&](const Finished& f) {
    const Job& job = jobs[to_run[f.index]];
    Record record{{"output", job.output}, {"scene", job.scene}, {"line", job.line}};
    const bool ok = f.exit_code == 0 && fs::exists(job.output_path);
    record["ok"] = ok;
    record["sha256"] = ok ? Record(file_sha256_hex(job.output_path).value_or("")) : Record(nullptr);
    record["seconds"] = std::round(f.seconds * 1000) / 1000;
    read_output(f.output, !ok, record);
    record["exit_code"] = f.exit_code;
    if (ok) {
      const std::vector<std::string> files = read_deps(deps_folder.path + "/" + std::to_string(f.index) + ".d");
      record["files"] = files;
      record["inputs"] = inputs_hash(job, files);
    }
    log << record.dump(-1, ' ', false, Record::error_handler_t::replace) << "\n" << std::flush;
    records[to_run[f.index]] = std::move(record);
    progress.step();
  });
  log.close();

  // The whole file again, one line a job in the job list's order.
  std::string text;
  std::size_t failed = 0, skipped = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    text += records[i].dump(-1, ' ', false, Record::error_handler_t::replace) + "\n";
    if (!records[i].value("ok", false)) ++failed;
    if (records[i].value("skipped", false)) ++skipped;
  }
  r3d::write_text_atomically(results_path, text);

  if (!args.assemble.empty() && failed == 0) {
    std::vector<std::string> frames;
    for (const Job& job : jobs) frames.push_back(job.output_path);
    r3d::write_animation(frames, (fs::path(args.out_dir) / args.assemble).string(), args.fps);
  }
  if (failed > 0) {
    // The failures stay visible even with -q: each at its job.
    for (std::size_t i = 0; i < records.size(); ++i)
      if (!records[i].value("ok", false))
        std::cerr << (args.animate ? args.input : fmt::format("{}:{}", args.input, jobs[i].line)) << ": job '"
                  << (jobs[i].output.empty() ? "?" : jobs[i].output) << "' failed: " << first_error(records[i]) << "\n";
  }
  if (!args.quiet)
    std::cerr << fmt::format("batch: {} jobs, {} rendered, {} up to date, {} failed; results in {}\n", jobs.size(),
                             jobs.size() - skipped - failed, skipped, failed, results_path);
  return failed ? 1 : 0;
}

}  // namespace cli::batch
