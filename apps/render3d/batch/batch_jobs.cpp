#include "batch_jobs.h"

#include "r3d/core/diagnostics.h"
#include "r3d/core/error.h"
#include "r3d/io/atomic_file.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <sstream>

namespace cli::batch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A problem with one line, told at its place.
struct LineError {
  std::string message;
  int column = 1;
};

std::string join(const std::vector<std::string>& words, const char* separator) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : separator) + w;
  return out;
}

// An option's value as the command line spells it: 320 -> "320", [320, 240] -> "320,240".
std::string option_word(const std::string& key, const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return v.dump();
  if (v.is_array()) {
    std::vector<std::string> items;
    for (const json& item : v) {
      if (!item.is_number() && !item.is_string())
        throw LineError{"\"" + key + "\": expected numbers or strings in the list, got " + item.dump()};
      items.push_back(option_word(key, item));
    }
    return join(items, ",");
  }
  throw LineError{"\"" + key + "\": expected a string, number, list or true/false, got " + v.dump()};
}

// A -D value as an OpenSCAD expression: numbers, strings, booleans, null (undef), lists.
std::string scad_value(const std::string& name, const json& v) {
  if (v.is_null()) return "undef";
  if (v.is_boolean() || v.is_number() || v.is_string()) return v.dump();
  if (v.is_array()) {
    std::vector<std::string> items;
    for (const json& item : v) items.push_back(scad_value(name, item));
    std::string list = "[";  // (appended, not concatenated: GCC 12's -Wrestrict false positive)
    list += join(items, ", ");
    list += "]";
    return list;
  }
  throw LineError{"\"D\": " + name + ": an object is no OpenSCAD value"};
}

// The words for "D": {"name": value, ...} or ["name=expression", ...].
void add_defines(const json& d, std::vector<std::string>& args) {
  if (d.is_object()) {
    for (const auto& [name, value] : d.items()) {
      args.push_back("-D");
      args.push_back(name + "=" + scad_value(name, value));
    }
  } else if (d.is_array()) {
    for (const json& item : d) {
      if (!item.is_string()) throw LineError{"\"D\": expected \"name=expression\" strings, got " + item.dump()};
      args.push_back("-D");
      args.push_back(item.get<std::string>());
    }
  } else {
    throw LineError{"\"D\": expected {\"name\": value, ...} or [\"name=expression\", ...]"};
  }
}

// Keys the batch itself sets for every run, or that name files outside OUT.
bool reserved(const std::string& key) {
  return key == "o" || key == "d" || key == "deps" || key == "diagnostics" || key == "aov";
}

Job make_job(const json& j, const std::string& job_dir, const std::string& out_dir) {
  if (!j.is_object()) throw LineError{"a job is a JSON object, e.g. {\"scene\": \"a.scad\", \"output\": \"a.png\"}"};
  Job job;
  const auto scene = j.find("scene");
  if (scene == j.end() || !scene->is_string() || scene->get<std::string>().empty())
    throw LineError{"the job has no \"scene\" (the scene or mesh file, relative to the job file)"};
  const fs::path scene_path(scene->get<std::string>());
  job.scene = (scene_path.is_absolute() ? scene_path : fs::path(job_dir) / scene_path).lexically_normal().string();
  if (const auto out = j.find("output"); out != j.end()) {
    if (!out->is_string() || out->get<std::string>().empty()) throw LineError{"\"output\": expected a file name"};
    job.output = out->get<std::string>();
    // Inside OUT: a job list from elsewhere must not write over other files.
    const fs::path o = fs::path(job.output).lexically_normal();
    if (o.is_absolute() || o.empty() || *o.begin() == "..")
      throw LineError{"\"output\": '" + job.output + "' is outside the output folder (give a path relative to it)"};
  } else {
    job.output = scene_path.stem().string() + ".png";
  }
  job.output_path = (fs::path(out_dir) / job.output).lexically_normal().string();
  for (const auto& [key, value] : j.items()) {
    if (key == "scene" || key == "output") continue;
    if (reserved(key))
      throw LineError{"\"" + key + "\" cannot be set in a batch (" +
                      (key == "aov" ? std::string("it names files outside OUT") : "the batch sets it") + ")"};
    if (key == "D") {
      add_defines(value, job.args);
    } else if (key == "t") {
      if (!value.is_number()) throw LineError{"\"t\": expected a number ($t, 0 <= t < 1 for frames)"};
      job.args.push_back("--t=" + value.dump());
    } else if (value.is_boolean()) {
      // A flag: true gives it, false leaves it out ("shadows": false is --no-shadows).
      if (value.get<bool>()) job.args.push_back((key.size() == 1 ? "-" : "--") + key);
      else if (key == "shadows") job.args.push_back("--no-shadows");
    } else if (!value.is_null()) {
      job.args.push_back((key.size() == 1 ? "-" : "--") + key + "=" + option_word(key, value));
    }
    if (key == "threads") job.sets_threads = true;
  }
  job.request = j.dump();  // nlohmann::json keeps keys sorted
  return job;
}

}  // namespace

std::vector<Job> read_job_file(const std::string& path, const std::string& out_dir) {
  const std::string text = r3d::read_text_file(path);
  const std::string job_dir = fs::path(path).parent_path().string();
  std::vector<Job> jobs;
  std::map<std::string, int> lines_of_outputs;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    Job job;
    try {
      json j;
      try {
        j = json::parse(line);
      } catch (const json::parse_error& e) {
        // "[json.exception.parse_error.101] parse error at line 1, column 7: ..." -> the reason.
        std::string what = e.what();
        if (const auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
        throw LineError{"not a JSON object: " + what, int(e.byte ? e.byte : 1)};
      }
      job = make_job(j, job_dir, out_dir);
    } catch (const LineError& e) {
      r3d::Diagnostic d{r3d::Diagnostic::Severity::error, e.message, r3d::SourceLoc{path, number, e.column}, {}};
      job.error = d.json();
    }
    job.line = number;
    if (!job.output.empty()) {
      const auto [it, fresh] = lines_of_outputs.emplace(job.output_path, number);
      if (!fresh)
        throw r3d::UsageError("jobs on lines " + std::to_string(it->second) + " and " + std::to_string(number) +
                                  " both write '" + job.output + "'",
                              r3d::SourceLoc{path, number, 1});
    }
    jobs.push_back(std::move(job));
  }
  return jobs;
}

std::vector<Job> animation_jobs(const std::string& scene, int frames, const std::string& out_dir,
                                const std::vector<std::string>& extra_args) {
  std::vector<Job> jobs;
  for (int i = 0; i < frames; ++i) {
    Job job;
    job.scene = scene;
    job.output = fmt::format("frame{:05d}.png", i);  // OpenSCAD's names for animation frames
    job.output_path = (fs::path(out_dir) / job.output).lexically_normal().string();
    const double t = double(i) / frames;
    job.args = {"--t=" + json(t).dump()};
    job.args.insert(job.args.end(), extra_args.begin(), extra_args.end());
    for (const auto& a : extra_args)
      if (a == "--threads" || a.rfind("--threads=", 0) == 0) job.sets_threads = true;
    job.request = json{{"scene", scene}, {"output", job.output}, {"t", t}, {"args", extra_args}}.dump();
    jobs.push_back(std::move(job));
  }
  return jobs;
}

}  // namespace cli::batch
