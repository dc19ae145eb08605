"""Type stubs of the compiled module render3d._render3d (pybind11). World units, Z up,
angles in degrees, colours linear 0..1 unless a docstring says otherwise."""

import os
from typing import Any, Callable, Literal, Mapping, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt
from typing_extensions import TypedDict, Unpack

__version__: str

_PathLike = Union[str, os.PathLike[str]]
_Vec3 = Union[Sequence[float], npt.NDArray[np.floating[Any]]]
_Color = Union[str, Sequence[float]]  # (r, g, b[, a]) linear, or "#rrggbb" / a CSS name (sRGB)
_Bounds = Tuple[Tuple[float, float, float], Tuple[float, float, float]]
_ShadingName = Literal["flat", "gouraud", "phong", "wireframe", "hidden-line"]
_AovName = Literal["depth", "id", "normal"]

# ---- errors ---------------------------------------------------------------------------------

class Error(Exception):
    """Base of every render3d error, with the source location when known."""
    message: str
    file: Optional[str]
    line: int  # 1-based, 0 = unknown
    column: int  # 1-based, 0 = unknown
    notes: Sequence[str]  # the macro expansion trace

class ParseError(Error): ...
class EvalError(Error): ...
class GeometryError(Error): ...
class IoError(Error, OSError): ...
class UsageError(Error, ValueError): ...
class SceneWarning(UserWarning):
    """A warning (or note) from loading a scene; str() is the compiler-style text."""
    message: str
    severity: Literal["warning", "note"]
    file: Optional[str]
    line: int  # 1-based, 0 = unknown
    column: int  # 1-based, 0 = unknown
    notes: Sequence[str]  # the macro expansion trace

# ---- images ---------------------------------------------------------------------------------

class Image:
    """Linear float pixels, row 0 at the top; RGBA premultiplied. np.asarray(img) is a
    zero-copy, writable (H, W, C) float32 view."""
    @overload
    def __init__(self, width: int, height: int, channels: int = 4, fill: float = 0.0) -> None: ...
    @overload
    def __init__(self, array: npt.ArrayLike) -> None:
        """A copy of a float array of shape (H, W) or (H, W, C), C = 1..4."""
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def channels(self) -> int: ...
    @property
    def shape(self) -> Tuple[int, int, int]:
        """(height, width, channels)"""
    def to_uint8(self) -> npt.NDArray[np.uint8]:
        """(H, W, C) 8-bit sRGB codes, straight alpha: what a PNG of the image holds."""
    def copy(self) -> Image: ...
    def __eq__(self, other: object) -> bool: ...
    def __ne__(self, other: object) -> bool: ...
    def _repr_png_(self) -> bytes: ...

def write_image(image: Image, path: _PathLike) -> None:
    """.png .jpg .tif: 8-bit sRGB, straight alpha; .exr: linear float. Raises IoError."""
def write_data_image(image: Image, path: _PathLike) -> None:
    """Raw values (ids): .png 16-bit integers, .exr float."""
def read_image(path: _PathLike) -> Image:
    """Linear float, premultiplied; 8/16-bit files taken as sRGB. Raises IoError."""
def read_data_image(path: _PathLike) -> Image:
    """Raw values: integer files give their integer codes."""
def linear_to_srgb(value: float) -> float: ...
def srgb_to_linear(value: float) -> float: ...

class CompareResult:
    """Metrics over the compared pixels in sRGB units of 0..1; truthy when it passed."""
    @property
    def pixels(self) -> int: ...
    @property
    def compared(self) -> int: ...
    @property
    def failed(self) -> int: ...
    @property
    def coverage_mismatch(self) -> int: ...
    @property
    def masked(self) -> int: ...
    @property
    def mean_error(self) -> float: ...
    @property
    def rms_error(self) -> float: ...
    @property
    def max_error(self) -> float: ...
    @property
    def psnr(self) -> float: ...
    @property
    def max_x(self) -> int: ...
    @property
    def max_y(self) -> int: ...
    @property
    def passed(self) -> bool: ...
    @property
    def diff(self) -> Image:
        """RGB: error x 10, masked pixels blue, coverage mismatch magenta."""
    def summary(self) -> str: ...
    def json(self) -> str: ...
    def to_dict(self) -> dict[str, Union[int, float, bool]]: ...
    def __bool__(self) -> bool: ...

def compare(
    a: Image,
    b: Image,
    threshold: float = 2 / 255,
    allowed_fraction: float = 0.0,
    allowed_coverage: float = 0.0,
    edge_band: Optional[int] = None,
    ids: Optional[Union[Image, npt.ArrayLike]] = None,
) -> CompareResult:
    """As `render3d diff`; edge_band defaults to 2 pixels with ids, else 0."""

# ---- meshes ---------------------------------------------------------------------------------

class Mesh:
    """Immutable triangle mesh, world units; arrays are read-only zero-copy views."""
    def __init__(self, vertices: npt.ArrayLike, faces: npt.ArrayLike, normals: Optional[npt.ArrayLike] = None) -> None:
        """vertices (N, 3) numbers, faces (M, 3) integer indices in 0..N-1 (counter-clockwise
        from outside), normals (N, 3). Raises ValueError on bad shapes, dtypes, values."""
    @property
    def vertices(self) -> npt.NDArray[np.float64]:
        """(N, 3)"""
    @property
    def faces(self) -> npt.NDArray[np.uint32]:
        """(M, 3)"""
    @property
    def normals(self) -> Optional[npt.NDArray[np.float64]]:
        """(N, 3) unit vertex normals, or None"""
    @property
    def vertex_count(self) -> int: ...
    @property
    def triangle_count(self) -> int: ...
    @property
    def has_normals(self) -> bool: ...
    def bounds(self) -> Optional[_Bounds]: ...
    def transformed(self, matrix: npt.ArrayLike) -> Mesh:
        """A copy with a 4x4 (or 3x4) affine matrix, rows first (p' = M p), applied."""
    def with_vertex_normals(self, crease_degrees: float = 30.0) -> Mesh: ...
    def topology(self) -> dict[str, Union[bool, int]]:
        """{'closed': bool, 'boundary_edges': int, 'rejected_faces': int}"""
    def __len__(self) -> int: ...

def read_mesh(path: _PathLike) -> Mesh:
    """.stl .obj .off .ply. Raises IoError or GeometryError."""
def write_mesh(mesh: Mesh, path: _PathLike) -> None: ...

# ---- scenes ---------------------------------------------------------------------------------

class Camera:
    def __init__(
        self,
        *,
        eye: _Vec3 = (1, -1, 1),
        center: _Vec3 = (0, 0, 0),
        up: _Vec3 = (0, 0, 1),
        fov: float = 45.0,
        projection: Literal["perspective", "parallel"] = "perspective",
        view_height: float = 0.0,
        near_plane: float = 0.0,
        far_plane: float = 0.0,
        vanishing: _Vec3 = (0, 0, 0),
    ) -> None:
        """fov: vertical degrees; view_height: parallel projection's visible height (0 =
        from fov); near/far planes: distances from the eye (0 = fitted)."""
    @staticmethod
    def from_values(values: Sequence[float]) -> Camera:
        """6 (eye, center), 9 (eye, center, up) or OpenSCAD's 7 (tx, ty, tz, rx, ry, rz, dist)."""
    eye: Tuple[float, float, float]
    center: Tuple[float, float, float]
    up: Tuple[float, float, float]
    vanishing: Tuple[float, float, float]
    fov: float
    projection: str
    view_height: float
    near_plane: float
    far_plane: float
    @property
    def distance(self) -> float: ...

class Light:
    def __init__(
        self,
        *,
        direction: Optional[_Vec3] = None,
        position: Optional[_Vec3] = None,
        color: _Color = (1, 1, 1),
        intensity: float = 1.0,
        shadows: bool = True,
        size: float = 0.0,
        samples: int = 1,
    ) -> None:
        """direction: towards the light (directional); position: world units (point light);
        size > 0: an area light of that side, samples x samples points (ray traced)."""
    @property
    def kind(self) -> Literal["directional", "point"]: ...
    direction: Tuple[float, float, float]
    position: Tuple[float, float, float]
    color: Tuple[float, float, float]
    intensity: float
    shadows: bool
    @property
    def size(self) -> float: ...
    @property
    def samples(self) -> int: ...

class Material:
    def __init__(
        self,
        *,
        color: Optional[_Color] = None,
        ambient: float = 0.1,
        diffuse: float = 0.7,
        specular: float = 0.3,
        shininess: float = 32.0,
        alpha: Optional[float] = None,
        shading: _ShadingName = "phong",
        reflect: float = 0.0,
        ior: float = 1.0,
    ) -> None:
        """I = ambient*C + sum intensity*(diffuse*C*(N.L) + specular*(N.H)^shininess);
        reflect and ior: ray traced (renderer="raytrace") only."""
    color: Tuple[float, float, float]
    alpha: float
    ambient: float
    diffuse: float
    specular: float
    shininess: float
    shading: str
    reflect: float
    ior: float

class Object:
    """A view of one object of a scene."""
    @property
    def mesh(self) -> Mesh: ...
    material: Material  # a copy: assign a whole Material
    name: str
    two_sided: bool
    @property
    def index(self) -> int: ...
    @property
    def source(self) -> Optional[Tuple[str, int, int]]: ...

class Scene:
    def __init__(self) -> None: ...
    @overload
    def add(self, mesh: Mesh, material: Optional[Material] = None, name: str = "") -> Object: ...
    @overload
    def add(self, solid: Solid, material: Optional[Material] = None, name: str = "") -> list[Object]: ...
    @property
    def objects(self) -> list[Object]: ...
    camera: Optional[Camera]  # a copy
    lights: list[Light]  # a copy; [] = the default light
    def bounds(self) -> Optional[_Bounds]: ...
    def copy(self) -> Scene: ...
    def __len__(self) -> int: ...
    def _repr_png_(self) -> bytes: ...

_Defines = Optional[Union[Mapping[str, Any], Sequence[str]]]
_Echo = Optional[Union[Callable[[str], Any], Literal[False]]]

def load_scene(
    path: _PathLike,
    *,
    defines: _Defines = None,
    library_paths: Optional[Sequence[_PathLike]] = None,
    t: float = 0.0,
    echo: _Echo = None,
    files: Optional[list[str]] = None,
) -> Scene:
    """.scad/.r3d scenes and mesh files. defines: {name: value} or ['name=expr'] (-D);
    t: $t; echo: None prints ECHO lines, a callable gets each, False drops them; files: a list
    the files the scene read are appended to (as render3d -d lists them)."""

# ---- CSG ------------------------------------------------------------------------------------

class Solid:
    """Lazy CSG tree; evaluated exactly when added to a Scene or by to_mesh()/parts()."""
    def __init__(self, mesh: Mesh, name: str = "mesh") -> None: ...
    def __add__(self, other: Solid) -> Solid: ...
    def __sub__(self, other: Solid) -> Solid: ...
    def __mul__(self, other: Solid) -> Solid: ...
    def translate(self, v: _Vec3) -> Solid: ...
    def scale(self, v: Union[float, _Vec3]) -> Solid: ...
    def rotate(self, a: Union[float, _Vec3], v: Optional[_Vec3] = None) -> Solid: ...
    def mirror(self, v: _Vec3) -> Solid: ...
    def multmatrix(self, m: npt.ArrayLike) -> Solid: ...
    def color(self, c: _Color, alpha: Optional[float] = None) -> Solid: ...
    def material(self, material: Material) -> Solid: ...
    def to_mesh(self) -> Mesh: ...
    def parts(self) -> list[Tuple[Mesh, Material]]: ...
    @property
    def name(self) -> str: ...
    def _repr_png_(self) -> bytes: ...

def cube(size: Union[float, _Vec3] = 1.0, center: bool = False) -> Solid: ...
def sphere(r: float = 1.0, *, d: Optional[float] = None, fn: float = 0.0, fa: float = 12.0, fs: float = 2.0) -> Solid: ...
def cylinder(
    h: float = 1.0,
    r: Optional[float] = None,
    *,
    r1: Optional[float] = None,
    r2: Optional[float] = None,
    center: bool = False,
    d: Optional[float] = None,
    d1: Optional[float] = None,
    d2: Optional[float] = None,
    fn: float = 0.0,
    fa: float = 12.0,
    fs: float = 2.0,
) -> Solid: ...
def polyhedron(points: Sequence[_Vec3], faces: Sequence[Sequence[int]]) -> Solid: ...
def union(*solids: Solid) -> Solid: ...
def difference(*solids: Solid) -> Solid: ...
def intersection(*solids: Solid) -> Solid: ...

# ---- rendering ------------------------------------------------------------------------------

_CameraArg = Optional[Union[Camera, Sequence[float]]]
_Background = Optional[Union[Literal["transparent"], _Color]]

_NamedView = Literal["iso", "front", "back", "left", "right", "top", "bottom"]

class _RenderKeywords(TypedDict, total=False):
    """render()'s and render_file()'s keyword-only options (one list, as in py_render.cpp)."""
    view: Optional[_NamedView]
    viewall: bool
    autocenter: bool
    projection: Optional[str]
    fov: Optional[float]
    scanline: bool
    shadows: Optional[bool]
    stereo: Optional[Literal["anaglyph", "side-by-side"]]
    eye_separation: Optional[float]
    axes: bool
    renderer: Literal["raster", "raytrace"]
    max_depth: int
    ao: int
    ao_distance: float

class _RenderFileKeywords(_RenderKeywords, total=False):
    defines: _Defines
    library_paths: Optional[Sequence[_PathLike]]
    t: float
    echo: _Echo
    files: Optional[list[str]]

# aov=None -> Image; one name -> its array; a list of names -> a dict.
@overload
def render(scene: Scene, imgsize: Tuple[int, int] = (800, 600), camera: _CameraArg = None,
           shading: Optional[_ShadingName] = None, aa: int = 1, background: _Background = None, threads: int = 0,
           aov: None = None, **keywords: Unpack[_RenderKeywords]) -> Image: ...
@overload
def render(scene: Scene, imgsize: Tuple[int, int] = (800, 600), camera: _CameraArg = None,
           shading: Optional[_ShadingName] = None, aa: int = 1, background: _Background = None, threads: int = 0,
           *, aov: _AovName, **keywords: Unpack[_RenderKeywords]) -> npt.NDArray[np.float32]: ...
@overload
def render(scene: Scene, imgsize: Tuple[int, int] = (800, 600), camera: _CameraArg = None,
           shading: Optional[_ShadingName] = None, aa: int = 1, background: _Background = None, threads: int = 0,
           *, aov: Union[list[_AovName], tuple[_AovName, ...]],
           **keywords: Unpack[_RenderKeywords]) -> Mapping[str, Union[Image, npt.NDArray[np.float32]]]: ...
@overload
def render_file(path: _PathLike, imgsize: Tuple[int, int] = (800, 600), camera: _CameraArg = None,
                shading: Optional[_ShadingName] = None, aa: int = 1, background: _Background = None, threads: int = 0,
                aov: None = None, **keywords: Unpack[_RenderFileKeywords]) -> Image: ...
@overload
def render_file(path: _PathLike, imgsize: Tuple[int, int] = (800, 600), camera: _CameraArg = None,
                shading: Optional[_ShadingName] = None, aa: int = 1, background: _Background = None, threads: int = 0,
                *, aov: _AovName, **keywords: Unpack[_RenderFileKeywords]) -> npt.NDArray[np.float32]: ...
@overload
def render_file(path: _PathLike, imgsize: Tuple[int, int] = (800, 600), camera: _CameraArg = None,
                shading: Optional[_ShadingName] = None, aa: int = 1, background: _Background = None, threads: int = 0,
                *, aov: Union[list[_AovName], tuple[_AovName, ...]],
                **keywords: Unpack[_RenderFileKeywords]) -> Mapping[str, Union[Image, npt.NDArray[np.float32]]]: ...

# ---- three-view drawings ----------------------------------------------------------------------

_LineKind = Literal["visible", "hidden", "thin", "center"]
_ViewName = Literal["front", "top", "right", "iso"]

class Drawing:
    """A three-view drawing on a sheet (mm, origin top-left, y down). Jupyter shows it as SVG."""
    @property
    def width(self) -> float: ...
    @property
    def height(self) -> float: ...
    @property
    def scale(self) -> float: ...  # sheet mm per world unit
    @property
    def scale_label(self) -> str: ...  # "2:1", "1:5"
    @property
    def angle(self) -> Literal["third", "first"]: ...
    @property
    def view_names(self) -> list[str]: ...
    @property
    def texts(self) -> list[str]: ...
    def view_box(self, name: _ViewName) -> Tuple[float, float, float, float]: ...
    def lines(self, view: Optional[_ViewName] = None, kind: Optional[_LineKind] = None) -> npt.NDArray[np.float64]: ...
    def count(self, kind: _LineKind) -> int: ...
    def svg(self) -> str: ...
    def to_image(self, dpi: float = 150.0) -> Image: ...
    def _repr_svg_(self) -> str: ...

def views(
    source: Union[Scene, Solid, _PathLike], *, angle: Literal["third", "first"] = "third", iso: bool = False,
    dimensions: bool = False, hidden: bool = True, scale: Union[None, float, str] = None, crease_angle: float = 40.0,
    merge: bool = True, defines: _Defines = None, library_paths: Optional[Sequence[_PathLike]] = None, t: float = 0.0, echo: _Echo = None,
) -> Drawing: ...
def write_views(
    source: Union[Drawing, Scene, Solid, _PathLike], path: _PathLike, *, dpi: float = 150.0,
    angle: Literal["third", "first"] = "third", iso: bool = False, dimensions: bool = False, hidden: bool = True,
    scale: Union[None, float, str] = None, crease_angle: float = 40.0, merge: bool = True, defines: _Defines = None,
    library_paths: Optional[Sequence[_PathLike]] = None, t: float = 0.0, echo: _Echo = None,
) -> Drawing: ...
