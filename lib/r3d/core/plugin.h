// render3d's plugins: shared modules opened with dlopen on first use, so that the libraries
// behind them (OpenImageIO, the editor's HTTP server) are loaded only by the runs that need
// them. They are found, in order: in RENDER3D_PLUGIN_DIR when it is set (and only there);
// next to the program or Python module holding the library; in ../lib/render3d from it (an
// installed bin/render3d); where `cmake --install` puts them; in the build tree.
#pragma once

#include <string>

namespace r3d {

// Opens plugin `file_name` ("librender3d_oiio.so") and returns the address of its function
// `entry_point`; the plugin stays loaded. On failure returns null with the reason in
// `why_not` (which files were looked for, or the loader's message).
void* open_plugin(const std::string& file_name, const char* entry_point, std::string& why_not);

}  // namespace r3d
