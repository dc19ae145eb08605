// Renders a triangle through the installed library and checks that it covers the centre.
#include <r3d/render/renderer.h>

#include <cstdio>

int main() {
  r3d::Mesh m;
  m.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  r3d::Scene scene;
  scene.add(m);
  r3d::Camera cam;
  cam.eye = {0, 0, 3};
  cam.up = {0, 1, 0};
  scene.camera = cam;
  r3d::RenderOptions opt;
  opt.width = 64;
  opt.height = 48;
  opt.transparent = true;
  const r3d::RenderResult r = r3d::render(scene, opt);
  const float alpha = r.color.at(32, 24, 3);
  std::printf("centre alpha %.1f\n", alpha);
  return alpha == 1.0f ? 0 : 1;
}
