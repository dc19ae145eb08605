#include "fuzz_bodies.h"

#include "r3d/core/error.h"
#include "r3d/io/mesh_io.h"
#include "r3d/lang/interpreter.h"
#include "r3d/lang/lexer.h"
#include "r3d/lang/parser.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace r3d::fuzz {
namespace {

// A private folder for the files an input becomes (shared memory when there is some).
// Removed at a normal exit (the unit tests, a fuzz run's end); a crash leaves it to look at.
struct Scratch {
  std::filesystem::path dir;
  Scratch() {
    const std::filesystem::path base = std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
    dir = base / ("r3d-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

const std::filesystem::path& scratch() {
  static const Scratch s;
  return s.dir;
}

bool same_tree(const lang::Expr* a, const lang::Expr* b);

bool same_arguments(const std::vector<lang::Argument>& a, const std::vector<lang::Argument>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || !same_tree(a[i].value.get(), b[i].value.get())) return false;
  return true;
}

// The bindings of a list-comprehension `for` and of the loops nested directly in it, and the
// innermost body: `for (i = a, j = b) e` prints as `for(i = a) (for(j = b) (e))`, as OpenSCAD
// prints it, and both are the same loops.
const lang::Expr* for_bindings(const lang::Expr* e, std::vector<const lang::Argument*>& out) {
  while (e && e->kind == lang::ExprKind::lc_for && !e->args.empty()) {
    for (const auto& a : e->args) out.push_back(&a);
    e = e->item(0);
  }
  return e;
}

// The same expression, whatever the source locations: printing and parsing again must keep
// the meaning, not just the text (`(-x).y` once printed as `-x.y`, which reads as `-(x.y)`).
// Numbers compare as printed (printing rounds as OpenSCAD does).
bool same_tree(const lang::Expr* a, const lang::Expr* b) {
  if (!a || !b) return a == b;
  // A literal too large for a double prints as OpenSCAD prints it, "inf", which reads back as a
  // variable of that name: accepted, OpenSCAD's echo output matters more here.
  if (a->kind == lang::ExprKind::number && !std::isfinite(a->number))
    return b->kind == lang::ExprKind::identifier && b->text == lang::to_source(*a);
  if (a->kind != b->kind || a->text != b->text || a->boolean != b->boolean) return false;
  if (a->kind == lang::ExprKind::lc_for && !a->args.empty()) {
    std::vector<const lang::Argument*> ba, bb;
    const lang::Expr* body_a = for_bindings(a, ba);
    const lang::Expr* body_b = for_bindings(b, bb);
    if (ba.size() != bb.size()) return false;
    for (std::size_t i = 0; i < ba.size(); ++i)
      if (ba[i]->name != bb[i]->name || !same_tree(ba[i]->value.get(), bb[i]->value.get())) return false;
    return same_tree(body_a, body_b);
  }
  if ((a->kind == lang::ExprKind::unary || a->kind == lang::ExprKind::binary) && a->op != b->op) return false;
  if (a->kind == lang::ExprKind::number && lang::to_source(*a) != lang::to_source(*b)) return false;
  if (a->items.size() != b->items.size() || a->params.size() != b->params.size()) return false;
  for (std::size_t i = 0; i < a->items.size(); ++i)
    if (!same_tree(a->item(i), b->item(i))) return false;
  for (std::size_t i = 0; i < a->params.size(); ++i)
    if (a->params[i].name != b->params[i].name ||
        !same_tree(a->params[i].default_value.get(), b->params[i].default_value.get()))
      return false;
  return same_arguments(a->args, b->args) && same_arguments(a->update, b->update);
}

void check_round_trip(const lang::Expr& e) {
  const std::string text = lang::to_source(e);
  lang::ExprPtr parsed;
  try {
    parsed = lang::parse_expression(text, "round-trip");
  } catch (const Error& err) {
    // Every binary operation prints in parentheses, as OpenSCAD echoes it, and each bracket
    // is 3 levels of the parser's recursion: text nested near the parser's limit (2000) can
    // print past it. Only echo prints, and nothing reads it back, so the check skips such
    // text; a printer bug shows on shallow input as well.
    if (err.message().find("nested too deeply") != std::string::npos) return;
    bug("to_source printed what does not parse: " + text + "\n" + err.formatted());
  }
  const std::string again = lang::to_source(*parsed);
  if (again != text) bug("to_source round trip differs:\n  " + text + "\n  " + again);
  if (!same_tree(&e, parsed.get())) bug("to_source printed an expression that parses to another: " + text);
}

}  // namespace

void parse_one(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // On a 64 MB stack, as eval_one's evaluation (render3d evaluates on 512 MB): a chain of
  // binary operators is as deep as it is long, and printing a 25 KB one under ASan overflowed
  // the main thread's 8 MB.
  lang::run_with_stack(std::size_t(64) << 20, [&] {
    try {
      lang::lex(text, "fuzz.scad");
    } catch (const ParseError&) {
    }
    lang::Program program;
    try {
      program = lang::parse(text, "fuzz.scad");
    } catch (const ParseError&) {
      return;
    }
    for (const auto& st : program.statements)
      if (st->kind == lang::StmtKind::assignment && st->expr) check_round_trip(*st->expr);
  });
}

void eval_one(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lang::EvalOptions options;
  options.use_openscadpath = false;
  options.use_system_libraries = false;
  options.max_recursion = 200;
  options.stack_size = std::size_t(64) << 20;
  // Small scenes: ten times the executions a second of 20000 steps (docs/testing.md).
  // R3D_FUZZ_MAX_STEPS=30000 lets exact CSG of two cubes (1000 steps a triangle) through.
  static const std::uint64_t max_steps = [] {
    const char* env = std::getenv("R3D_FUZZ_MAX_STEPS");
    return env ? std::strtoull(env, nullptr, 10) : 2000;
  }();
  options.max_steps = max_steps;
  options.max_fragments = 100;
  Diagnostics diagnostics;
  try {
    // Relative include/use/import look in the scratch folder, which holds only mesh inputs.
    lang::evaluate_source(text, (scratch() / "fuzz.scad").string(), options, diagnostics);
  } catch (const Error&) {
  }
}

void mesh_one(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return;
  static const char* kExt[] = {".stl", ".off", ".obj", ".ply"};
  const auto path = scratch() / (std::string("mesh") + kExt[data[0] % 4]);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  }
  try {
    MeshReadInfo info;
    const Mesh mesh = read_mesh(path.string(), &info);
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k)
        if (t[k] >= mesh.positions.size()) bug("read_mesh made a triangle with a vertex index out of range");
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size())
      bug("read_mesh made normals that do not match the vertices");
  } catch (const Error&) {
  }
}

}  // namespace r3d::fuzz
