// The scene language's entry points: a .scad/.r3d file -> CSG tree, camera, lights, echo output.
#pragma once

#include "r3d/core/diagnostics.h"
#include "r3d/csg/csg_tree.h"
#include "r3d/scene/camera.h"
#include "r3d/scene/light.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace r3d::lang {

struct EvalOptions {
  // -D overrides, "name=value", the value parsed as an expression (as OpenSCAD). A name the
  // file assigns gets the new value in place of the file's; others are added at the end.
  std::vector<std::string> defines;
  // Folders searched for include <f> / use <f> after the including file's own folder and the
  // OPENSCADPATH folders (render3d's stdlib folder, ...).
  std::vector<std::string> library_paths;
  bool use_openscadpath = true;  // read the OPENSCADPATH environment variable
  // Then render3d's standard library (use <render3d/NAME.scad>; lang/library_folder.h).
  bool use_standard_library = true;
  // Then OpenSCAD's own library folders (~/.local/share/OpenSCAD/libraries and
  // /usr/share/openscad/libraries, where Debian puts MCAD).
  bool use_system_libraries = true;
  // Deepest nesting of module and function calls (tail calls do not count, as in OpenSCAD).
  int max_recursion = 10000;
  // Stack of the evaluation thread; deeper recursion than it holds is an EvalError.
  std::size_t stack_size = std::size_t(512) << 20;
  // Limits for untrusted scenes (fuzzing, servers); 0 = none. max_steps bounds the work: each
  // expression evaluated, statement run and list element made counts one, each triangle put
  // through exact CSG during evaluation (projection, resize) 1000; operators, echo, assert and
  // builtin modules count the values they go through, nested lists all the way (rows may be
  // shared), a matrix product rows x inner x columns, search() terms x rows; offset() the
  // points it makes, a 2D minkowski() the product of its operands' points. max_fragments
  // bounds the fragments of a circle: $fn, or 360/$fa when $fn is 0 (the most $fa can give).
  // Going over either is an EvalError at the place where it happens.
  std::uint64_t max_steps = 0;
  int max_fragments = 0;
  // When set (a folder): the scene may read files only inside it, links resolved. include and
  // use may also read the library folders above; data files (import, surface, terrain,
  // molecules) only this folder. The editor sets the scene's folder, so that a scene from a
  // stranger cannot bring the user's other files into its messages.
  std::string confine_to;
  bool preview = false;  // $preview
  double time = 0;       // $t
  // Called with each "ECHO: ..." line as it is produced (also collected in EvalResult::echo).
  std::function<void(const std::string&)> on_echo;
};

// Runs f on a new thread with stack_size bytes of stack and rethrows what it throws (on the
// calling thread when no such thread can be made). Evaluation runs there, and so should other
// recursive work on syntax trees as deep as the parser allows (to_source, comparisons).
void run_with_stack(std::size_t stack_size, const std::function<void()>& f);

// What one statement of the main file's top level made (the editor maps objects to statements).
struct TopLevelNode {
  SourceLoc loc;      // the statement's first token
  std::string name;   // the module it calls ("translate", a module's name), "if" for if/else
  csg::NodePtr node;  // its solids
};

struct EvalResult {
  // The scene's solids (an empty group when there are none). With a '!' modifier, that subtree.
  csg::NodePtr root;
  // Subtrees marked '%': not part of root (OpenSCAD shows them transparent, never renders them).
  std::vector<csg::NodePtr> background;
  std::optional<Camera> camera;  // from camera(...); the last one wins
  std::vector<Light> lights;     // from light(...), in order
  double axes = 0;               // from axes(length): drawn axis length; 0 = no axes
  std::vector<std::string> echo; // "ECHO: ..." lines, formatted exactly as OpenSCAD 2021.01
  // root's parts by top-level statement, in order (statements that made nothing are left out;
  // with a '!' modifier, that one subtree).
  std::vector<TopLevelNode> top_level;
  // Every file the evaluation read, first read first: the main file (evaluate_file), include
  // and use files, and the data files of import(), surface() and the like (`render3d -d`,
  // batches' up-to-date check). Fonts are not listed.
  std::vector<std::string> files;
};

// Throws IoError when the file cannot be read, ParseError for a syntax error, EvalError for
// an evaluation error (unknown module/function/variable, double assignment, failed assert,
// recursion too deep); each with file:line:col and `note:` lines for the call chain.
// Warnings go to diagnostics.
EvalResult evaluate_file(const std::string& path, const EvalOptions& options, Diagnostics& diagnostics);
// `filename` names the text in messages; include/use resolve relative to its folder.
EvalResult evaluate_source(const std::string& text, const std::string& filename, const EvalOptions& options,
                           Diagnostics& diagnostics);

}  // namespace r3d::lang
