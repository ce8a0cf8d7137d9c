# What `meson install` adds beside the targets marked install: the public
# header, litgl.pc, and the installed copies of the scripts, which know
# where the library and litgl-compare's helper are from the bindir.

install_headers('../include/GL/litgl.h', subdir: 'GL')

pkgconfig = import('pkgconfig')
pkgconfig.generate(litgl_lib,
  name: 'litgl',
  description: 'OpenGL 1.x fixed-function lighting in C, over OSMesa, EGL or GLX',
  variables: ['litgl_run=${bindir}/litgl-run'],
)

install_copy = files('../tools/install_copy.py')

custom_target('litgl-run-installed',
  input: '../tools/litgl-run',
  output: 'litgl-run',
  command: [python, install_copy, '@INPUT@', '@OUTPUT@',
    'installed_lib=' + litgl_bin_to['libdir'] / 'liblitgl.so.0'],
  install: true,
  install_dir: get_option('bindir'),
  install_mode: 'rwxr-xr-x',
)

custom_target('litgl-compare-installed',
  input: '../tools/litgl-compare',
  output: 'litgl-compare',
  command: [python, install_copy, '@INPUT@', '@OUTPUT@',
    'INSTALLED_HELPER=' + litgl_bin_to['libexecdir'] / 'litgl' / 'litgl-compare-frames'],
  install: true,
  install_dir: get_option('bindir'),
  install_mode: 'rwxr-xr-x',
)
