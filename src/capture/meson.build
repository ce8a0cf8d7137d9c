# The capture module, liblitgl-capture.so: frames to PNG through
# OpenImageIO.  liblitgl does not link it: capture.c dlopens it from
# liblitgl's own folder (or this one, or LITGL_CAPTURE_MODULE) the first
# time a frame is captured, so a program litgl is preloaded into does not
# load OpenImageIO's few hundred libraries unless it asked for capture.
litgl_capture_module = shared_module('litgl-capture',
  files('png.cpp'),
  dependencies: [oiio_dep],
  gnu_symbol_visibility: 'hidden',
  # Installed beside liblitgl in a folder of litgl's own (capture.c looks
  # in <liblitgl's folder>/litgl/ too).
  install: true,
  install_dir: get_option('libdir') / 'litgl',
)
