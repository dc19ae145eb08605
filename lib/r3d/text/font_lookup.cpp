#include "r3d/text/font_lookup.h"

#include "r3d/core/code_location.h"
#include "r3d/core/error.h"

#include <fontconfig/fontconfig.h>

#include <cctype>
#include <filesystem>
#include <memory>
#include <mutex>

namespace r3d::text {
namespace {

struct PatternDeleter {
  void operator()(FcPattern* p) const { FcPatternDestroy(p); }
};
using Pattern = std::unique_ptr<FcPattern, PatternDeleter>;

// Where the system has no fontconfig file (a bare container): a cache folder (fontconfig
// complains without one) and no fonts but the bundled ones.
constexpr const char* kBareConfig =
    "<fontconfig><cachedir prefix=\"xdg\">fontconfig</cachedir></fontconfig>";

bool has_cache_folder(FcConfig* c) {
  FcStrList* folders = FcConfigGetCacheDirs(c);
  const bool any = folders && FcStrListNext(folders);
  if (folders) FcStrListDone(folders);
  return any;
}

// The system's fontconfig configuration, plus the fonts shipped beside the library (the
// Python wheel's render3d/fonts/, for machines with no fonts installed). The system file is
// parsed quietly into a configuration of our own: FcConfigFilename(nullptr) or
// FcInitLoadConfigAndFonts() would load fontconfig's default one first and print its errors
// on a machine without /etc/fonts.
FcConfig* load_config() {
  FcConfig* c = FcConfigCreate();
  if (!c) return nullptr;
  FcConfigParseAndLoad(c, nullptr, FcFalse);  // true even when there is no file
  if (!has_cache_folder(c))
    FcConfigParseAndLoadFromMemory(c, reinterpret_cast<const FcChar8*>(kBareConfig), FcFalse);
  std::error_code ec;
  const std::filesystem::path bundled = code_folder() / "fonts";
  if (!code_folder().empty() && std::filesystem::is_directory(bundled, ec))
    FcConfigAppFontAddDir(c, reinterpret_cast<const FcChar8*>(bundled.c_str()));
  FcConfigBuildFonts(c);
  return c;
}

// One configuration for the process, loaded on first use.
FcConfig* config() {
  static FcConfig* c = load_config();
  return c;
}

std::string get_string(FcPattern* p, const char* object, int n = 0) {
  FcChar8* s = nullptr;
  return FcPatternGetString(p, object, n, &s) == FcResultMatch ? reinterpret_cast<const char*>(s) : std::string();
}

// A name as fontconfig compares names: case and blanks ignored.
std::string folded(const std::string& s) {
  std::string r;
  for (char c : s)
    if (c != ' ') r += char(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

// Whether any of the match's values of `object` (a family has names in several languages)
// equals `wanted`.
bool has_value(FcPattern* match, const char* object, const std::string& wanted) {
  FcChar8* s = nullptr;
  for (int n = 0; FcPatternGetString(match, object, n, &s) == FcResultMatch; ++n)
    if (folded(reinterpret_cast<const char*>(s)) == folded(wanted)) return true;
  return false;
}

}  // namespace

std::string FontMatch::describe() const { return family + ":style=" + style + " (" + file + ")"; }

FontMatch find_font(const std::string& spec) {
  static std::mutex m;  // fontconfig's configuration is not safe to share between threads
  std::lock_guard lock(m);
  const std::string name = spec.empty() ? kDefaultFont : spec;
  if (!config()) throw Error("fontconfig could not load its configuration");
  Pattern pattern(FcNameParse(reinterpret_cast<const FcChar8*>(name.c_str())));
  if (!pattern) throw Error("font \"" + name + "\" is not a valid fontconfig pattern");
  const std::string family = get_string(pattern.get(), FC_FAMILY);
  const std::string style = get_string(pattern.get(), FC_STYLE);
  FcPatternAddBool(pattern.get(), FC_SCALABLE, FcTrue);  // outlines only, never bitmaps
  FcConfigSubstitute(config(), pattern.get(), FcMatchPattern);
  FcDefaultSubstitute(pattern.get());
  FcResult result = FcResultNoMatch;
  Pattern match(FcFontMatch(config(), pattern.get(), &result));
  if (!match || result != FcResultMatch) throw Error("no font found for \"" + name + "\" (is fontconfig set up?)");
  FontMatch f;
  f.family = get_string(match.get(), FC_FAMILY);
  f.style = get_string(match.get(), FC_STYLE);
  f.file = get_string(match.get(), FC_FILE);
  if (f.file.empty()) throw Error("the font found for \"" + name + "\" has no file");
  int index = 0;
  if (FcPatternGetInteger(match.get(), FC_INDEX, 0, &index) == FcResultMatch) f.index = index;
  f.family_matched = family.empty() || has_value(match.get(), FC_FAMILY, family);
  f.style_matched = style.empty() || has_value(match.get(), FC_STYLE, style);
  return f;
}

}  // namespace r3d::text
