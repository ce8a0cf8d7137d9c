# litgl under LD_PRELOAD in real programs (suite 'preload').
#
# The programs here are built WITHOUT litgl: each reaches GL its own way
# (linked to libOSMesa, to libOpenGL + libEGL, to libGL, or by dlopen +
# dlsym) and check_preload.py runs them with LD_PRELOAD=liblitgl.so.  The
# -linked twins are the same programs linked to litgl, to show the
# preloaded run gives the same colours.  None links OpenImageIO (it would
# bring libGLX and libGLdispatch into an OSMesa program); they write PPM
# and preload-image (OpenImageIO) compares.
#
# check_preload.py also drives piglit, glxgears under Xvfb, litgl-run,
# litgl-render --backend egl, and a ThreadSanitizer build of litgl and of
# preload-threads in a build directory of its own (tsan/ below this one).
# It installs a missing Debian package itself (as root) and fails with a
# clear message when it cannot.

egl_dep = dependency('egl')
opengl_dep = dependency('opengl')
glx_gl_dep = dependency('gl')
x11_dep = dependency('x11')

# Headers only, for the program that links no GL library.
gl_headers_dep = [
  osmesa_dep.partial_dependency(compile_args: true, includes: true),
  egl_dep.partial_dependency(compile_args: true, includes: true),
  glx_gl_dep.partial_dependency(compile_args: true, includes: true),
]

prog_common = files('prog.c', 'lit_scene.c', '../../tools/common/options.c')

preload_programs = {
  'osmesa': [files('osmesa.c', 'direct.c'), [osmesa_dep]],
  'egl': [files('egl.c', 'egl_setup.c', 'direct.c'), [egl_dep, opengl_dep]],
  'glx': [files('glx.c', 'glx_setup.c', 'direct.c'), [glx_gl_dep, x11_dep]],
  'threads': [files('threads.c', 'egl_setup.c', 'direct.c'), [osmesa_dep, egl_dep, opengl_dep, thread_dep]],
}

preload_exe = {}
foreach name, spec : preload_programs
  preload_exe += {name: executable('preload-' + name, spec[0], prog_common,
    dependencies: spec[1] + [dl_dep, m_dep])}
  # litgl first, so the linker binds GL names to it; --no-as-needed keeps
  # the GL library litgl looks its backend up in.
  preload_exe += {name + '-linked': executable('preload-' + name + '-linked', spec[0], prog_common,
    dependencies: [litgl_dep] + spec[1] + [dl_dep, m_dep],
    link_args: ['-Wl,--no-as-needed'])}
endforeach

# RUNPATH $ORIGIN finds libpreload-plugin.so beside it: glibc's dlopen
# searches its caller's RUNPATH, so the plugin is found only if litgl's
# dlopen leaves the program the caller.
preload_plugin = shared_module('preload-plugin', files('plugin.c'))
preload_dlopen = executable('preload-dlopen',
  files('dlopen.c', 'egl_setup.c', 'glx_setup.c'), prog_common,
  dependencies: gl_headers_dep + [x11_dep, dl_dep, m_dep],
  build_rpath: '$ORIGIN')

preload_image = executable('preload-image', files('image_check.c'),
  dependencies: [tools_common_dep])

check_preload = files('check_preload.py')
litgl_run_script = meson.project_source_root() / 'tools' / 'litgl-run'

preload_args = [
  check_preload,
  '--lib', litgl_lib,
  '--capture-module', litgl_capture_module,
  '--litgl-run', litgl_run_script,
  '--image', preload_image,
  '--source-root', meson.project_source_root(),
  '--build-root', meson.project_build_root(),
  '--work', meson.current_build_dir() / 'work',
]

program_args = [
  '--prog', preload_exe['osmesa'], '--prog', preload_exe['osmesa-linked'],
  '--prog', preload_exe['egl'], '--prog', preload_exe['egl-linked'],
  '--prog', preload_exe['glx'], '--prog', preload_exe['glx-linked'],
  '--prog', preload_exe['threads'], '--prog', preload_exe['threads-linked'],
  '--prog', preload_dlopen, '--plugin', preload_plugin,
]

preload_tests = {
  'litgl-run': 60,
  'osmesa': 120,
  'egl': 120,
  'glx': 120,
  'dlopen-osmesa': 120,
  'dlopen-egl': 120,
  'dlopen-glx': 120,
  'capture-osmesa': 120,
  'capture-egl': 120,
  'capture-glx': 120,
  'threads': 300,
  'threads-tsan': 900,
  'render-egl': 300,
  'piglit-gl-1.0-spot-light': 120,
  'piglit-two-sided-lighting': 120,
  'piglit-two-sided-lighting-separate-specular': 120,
  'piglit-gl-1.2-rescale-normal': 120,
  'piglit-dlist-color-material': 120,
  'piglit-draw-arrays-colormaterial': 120,
  'glxgears': 180,
}

foreach name, timeout : preload_tests
  test('preload-' + name, python,
    args: preload_args + program_args + ['--render', litgl_render, name],
    suite: 'preload',
    timeout: timeout,
    is_parallel: name != 'threads-tsan',
    # Alone and first (see tests/meson.build): meson waits for every running
    # test before a non-parallel one, leaving a core idle.
    priority: name == 'threads-tsan' ? 100 : 0,
  )
endforeach

# Buffer objects are shared between contexts that share, and so are
# litgl's CPU copies of them (src/vertex/buffers.c): a draw from a buffer
# made in another, sharing context is lit like one from its own.
test('preload-share-buffers', python,
  args: preload_args + program_args + ['--render', litgl_render, 'share-buffers'],
  suite: 'preload',
  timeout: 120,
)
