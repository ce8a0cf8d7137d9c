# litgl as installed (suite 'install'): each test stages `meson install
# --destdir` into work/<test>/stage and uses only what is there.  The
# compare tests run litgl-compare on glxgears and on two of Debian's GL
# screensavers (xscreensaver-gl), each starting its own Xvfb.

install_tests = {
  'staged': 180,
  'glxgears': 120,
  'compare-glxgears': 240,
  'compare-screensavers': 300,
}
foreach name, timeout : install_tests
  test('install-' + name, python,
    args: [files('check_install.py'),
      '--build-root', meson.project_build_root(),
      '--work', meson.current_build_dir() / 'work',
      '--version', meson.project_version(),
      '--prog-source', files('prog.c'),
      name],
    suite: 'install',
    timeout: timeout,
    depends: [litgl_lib, litgl_capture_module, litgl_render, litgl_demo, litgl_bench,
      litgl_compare_frames],
  )
endforeach
