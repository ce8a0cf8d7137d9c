# liblitgl.so: the rooms assembled into one libGL-style shared library.
subdir('api')

litgl_sources = files(
  'api/arrays.c',
  'api/vao.c',
  'api/draw_indexed.c',
  'api/attrib.c',
  'api/enable.c',
  'api/immediate.c',
  'api/light.c',
  'api/litgl.c',
  'api/matrix.c',
  'backend/emit.c',
  'backend/material.c',
  'backend/twoside.c',
  'capture/capture.c',
  'context/context.c',
  'context/egl.c',
  'context/glx.c',
  'context/interpose.c',
  'context/osmesa.c',
  'dlist/cae_window.c',
  'dlist/compsize.c',
  'dlist/dlist.c',
  'dlist/dlist_block.c',
  'dlist/list_forms.c',
  'dlist/record_arrays.c',
  'dlist/record_generic.c',
  'state/arrays.c',
  'state/attr_sizes.c',
  'state/attrib.c',
  'state/enable.c',
  'state/lighting.c',
  'state/matrix.c',
  'state/state.c',
  'vertex/draw.c',
  'vertex/gather.c',
  'vertex/overlap.c',
  'vertex/immediate.c',
  'api/buffers.c',
  'vertex/buffers.c',
  'vertex/imm_attribs.c',
  'api/raster.c',
  'vertex/raster.c',
  'api/eval.c',
  'api/texparam.c',
  'vertex/eval.c',
  'vertex/sparse.c',
  'vertex/refine_draw.c',
)

litgl_inc = include_directories('.', 'api', 'backend', 'context', 'dlist', 'state', 'vertex')

# The window-system headers only: litgl links no EGL, GLX or X library, it
# looks their functions up in whatever the program loaded.
winsys_headers_dep = [
  dependency('egl').partial_dependency(compile_args: true, includes: true),
  dependency('x11').partial_dependency(compile_args: true, includes: true),
  dependency('xcb').partial_dependency(compile_args: true, includes: true),
]

subdir('capture')

litgl_lib = shared_library('litgl',
  litgl_sources, api_gen_sources, api_gen_headers,
  include_directories: [litgl_inc, inc_public],
  dependencies: [light_dep, refine_dep, dl_dep, thread_dep, winsys_headers_dep],
  gnu_symbol_visibility: 'hidden',
  link_args: ['-Wl,-Bsymbolic-functions'],
  version: '0.1.0',
  soversion: '0',
  install: true,
)

litgl_dep = declare_dependency(
  link_with: litgl_lib,
  include_directories: inc_public,
)
