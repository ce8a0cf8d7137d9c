# src/refine: adaptive shading, GL-free; new vertices are lit through
# src/light.  A static library linked into liblitgl.so.
refine_lib = static_library('litgl_refine',
  files('refine.c', 'fill.c', 'samples.c', 'fan.c', 'outline.c', 'compact.c', 'triangulate.c', 'visible.c'),
  dependencies: light_dep,
  pic: true)

refine_dep = declare_dependency(link_with: refine_lib,
  include_directories: include_directories('.'),
  dependencies: light_dep)
