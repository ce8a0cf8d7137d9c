# tools: tools_common (geometry, materials, images, scenes; shared with the
# tests) and the headless renderer litgl-render.

# The image module, liblitgl-image.so: images read, written and compared
# through OpenImageIO, loaded by common/image.c on first use so that a
# process that touches no image does not link OIIO's few hundred
# libraries (common/image_module.h).  Installed beside the capture module.
litgl_image_module = shared_module('litgl-image', files('common/image_oiio.cpp'),
  dependencies: [oiio_dep],
  gnu_symbol_visibility: 'hidden',
  install: true,
  install_dir: get_option('libdir') / 'litgl',
)
# Where an installed tool finds it: relative to bindir (litgl-render, ...)
# and to <libexecdir>/litgl (litgl-compare-frames), or absolute.
tc_image_installed = [litgl_bin_to['libdir'] / 'litgl' / 'liblitgl-image.so']
if not get_option('libexecdir').startswith('/') and not get_option('libdir').startswith('/')
  tc_up_from_libexec = '../'
  foreach _ : get_option('libexecdir').split('/')
    tc_up_from_libexec += '../'
  endforeach
  tc_image_installed += [tc_up_from_libexec + get_option('libdir') / 'litgl' / 'liblitgl-image.so']
endif

tools_common = static_library('tools_common',
  files(
    'common/util.c',
    'common/options.c',
    'common/mesh.c',
    'common/ply.c',
    'common/teapot.c',
    'common/materials.c',
    'common/scene.c',
    'common/image.c',
  ),
  # The reference data is read in place, never copied into the build.
  c_args: ['-DTC_DEFAULT_DATA_DIR="@0@"'.format(shared_data),
           '-DTC_IMAGE_MODULE_INSTALLED="@0@"'.format(':'.join(tc_image_installed)),
           '-DTC_IMAGE_MODULE_BUILT="@0@"'.format(litgl_image_module.full_path())],
  dependencies: [dependency('dl'), dependency('threads'), m_dep],
)

# Include as "common/teapot.h" etc.  scene.c's GL calls are resolved by
# whatever the user links (litgl_dep or osmesa_dep); the other modules
# need no GL.
tools_common_dep = declare_dependency(
  link_with: tools_common,
  include_directories: include_directories('.'),
  dependencies: [dependency('dl'), dependency('threads'), m_dep],
)

# Geometry self-check: teapot normals outward and finite, bunny and sphere
# meshes well formed.
tools_common_check = executable('tools-common-check',
  files('common/check-geometry.c'),
  dependencies: [tools_common_dep],
)
test('tools-common-geometry', tools_common_check, suite: 'unit', timeout: 120)

# liblitgl comes from src/meson.build; until it exists only the library
# above is built.  litgl_dep goes first so litgl's gl* entry points are
# the ones the renderer binds to, not OSMesa's.
if is_variable('litgl_dep')
  litgl_render = executable('litgl-render',
    files('litgl-render.c'),
    dependencies: [litgl_dep, tools_common_dep, osmesa_dep, dependency('egl')],
    install: true, install_rpath: litgl_install_rpath,
  )
endif

# litgl-demo: a GLFW window showing the lighting live (tools/demo/).  The
# key handling (demo_controls) opens no window, so tests/demo tests it on
# its own.  litgl_dep
# goes first, ahead of libGL, so the demo's gl* calls bind to litgl; libGL
# stays in NEEDED (no --as-needed drop) because litgl's default context
# finds the GL below it with dlsym(RTLD_NEXT).
if is_variable('litgl_dep')
  glfw_dep = dependency('glfw3')
  gl_dep = dependency('gl')
  demo_controls = static_library('demo_controls',
    files('demo/controls.c'),
    dependencies: [tools_common_dep, m_dep],
  )
  demo_controls_dep = declare_dependency(
    link_with: demo_controls,
    include_directories: include_directories('.'),
    dependencies: [tools_common_dep, m_dep],
  )
  litgl_demo = executable('litgl-demo',
    files('litgl-demo.c', 'demo/view.c'),
    dependencies: [litgl_dep, demo_controls_dep, tools_common_dep, glfw_dep, gl_dep],
    link_args: ['-Wl,--no-as-needed'],
    install: true, install_rpath: litgl_install_rpath,
  )
endif

# litgl-bench (tools/litgl-bench.c, tools/bench/): kernel throughput, frame
# times against Mesa, pass-through overhead, the precision trade; CSV and a
# gnuplot PNG.  light_dep gives it the light core directly (the kernels and
# the reference), beside liblitgl for whole frames.  The smoke test runs it
# at tiny sizes and checks that the CSV and PNG are produced -- never the
# timings.
if is_variable('litgl_dep')
  litgl_bench = executable('litgl-bench',
    files('litgl-bench.c', 'bench/kernel.c', 'bench/frame.c', 'bench/trade.c', 'bench/trade_report.c', 'bench/smalldraw.c'),
    dependencies: [litgl_dep, light_dep, tools_common_dep, osmesa_dep, thread_dep, m_dep],
    install: true, install_rpath: litgl_install_rpath,
    # the trade runs conformance/oracle.c's program (LITGL_ORACLE overrides)
    c_args: ['-DLITGL_BENCH_ORACLE="' + (meson.project_build_root() / 'conformance' / 'litgl-oracle') + '"'],
  )
  # The pass-through probe, with litgl and without (bench/passthrough.sh
  # counts their instructions per frame under callgrind).
  executable('bench-passthrough', files('bench/passthrough.c'),
    dependencies: [litgl_dep, tools_common_dep, osmesa_dep])
  executable('bench-passthrough-mesa', files('bench/passthrough.c'),
    dependencies: [tools_common_dep, osmesa_dep])
  # The small-draw scene alone, for callgrind (bench/small_probe.c).
  executable('bench-small', files('bench/small_probe.c', 'bench/smalldraw.c'),
    dependencies: [litgl_dep, light_dep, osmesa_dep, m_dep])
  # One of litgl-bench's frames in one mode, for whole-process CPU figures (bench/frame_probe.c).
  executable('bench-frame', files('bench/frame_probe.c', 'bench/frame.c', 'bench/kernel.c'),
    dependencies: [litgl_dep, light_dep, tools_common_dep, osmesa_dep, thread_dep, m_dep])
  # One scene, vertex or adaptive shading, for callgrind (bench/refine_probe.c).
  executable('bench-refine', files('bench/refine_probe.c'),
    dependencies: [litgl_dep, tools_common_dep, osmesa_dep, m_dep])
  # Mesa alone: per-object draws against one batched draw (bench/batch_probe.c).
  executable('bench-batch', files('bench/batch_probe.c'), dependencies: [osmesa_dep, m_dep])
  test('bench-smoke', find_program('bench/smoke.sh'),
    args: [litgl_bench, meson.current_build_dir() / 'bench-smoke'],
    suite: 'bench', timeout: 600)
endif

# litgl-run: the LD_PRELOAD wrapper, a shell script.  The build's copy
# (build/tools/litgl-run) finds the build's library beside it, in ../src.
litgl_run_build = configure_file(input: 'litgl-run', output: 'litgl-run', copy: true)

# litgl-compare (a Python script: it drives apitrace, glretrace, litgl-run
# and gnuplot) and its image half litgl-compare-frames (OpenImageIO through
# the image module), installed in litgl's own libexec folder.
litgl_compare_frames = executable('litgl-compare-frames', files('compare/frames.c'),
  dependencies: [tools_common_dep],
  install: true, install_dir: get_option('libexecdir') / 'litgl')
litgl_compare_build = configure_file(input: 'litgl-compare', output: 'litgl-compare', copy: true)
