# conformance: litgl against Mesa (llvmpipe, softpipe), litgl's double
# reference, an independent truth evaluator and a per-pixel GLSL oracle;
# conformance/run orchestrates and writes the HTML report (issue 5).

# One light and one material through GL and for the light core: also built
# by the GL test harness (tests/gl/harness.c).
lit_state_dep = declare_dependency(
  sources: files('lit_state.c'),
  include_directories: include_directories('.'),
  dependencies: [light_dep],
)

# litgl first on the link line: its gl* entry points are the ones called.
litgl_conform = executable('litgl-conform',
  files('main.c', 'case.c', 'render.c', 'truth.c', 'compare.c', 'util.c',
        'sweep.c', 'repro.c', 'minimize.c', 'extremes.c', 'departures.c', 'scene.c'),
  dependencies: [litgl_dep, light_dep, lit_state_dep, tools_common_dep, osmesa_dep, m_dep],
)

# The per-pixel oracle links OSMesa alone: no litgl between it and the GL.
litgl_oracle = executable('litgl-oracle',
  files('oracle.c'),
  dependencies: [tools_common_dep, osmesa_dep, m_dep],
)

# The quick conformance run: a subset of every part (sweep, extremes,
# departures, scenes, oracle, report); fails on a broken threshold.  The
# full run is `conformance/run --build BUILD` (see conformance/README.md).
# Under the sanitizers (build-asan) the quick run and the contexts check run
# on llvmpipe alone: litgl's code above the backend is the same for both
# drivers, the plain build checks softpipe, and softpipe's contexts cost
# 4-9 times more under ASan's allocator (a 10-seed sweep: 2.4 s CPU plain,
# 10 s under ASan; llvmpipe 2.9 s and 7.8 s).
# Their sweeps take llvmpipe's vertices from the draw module's
# interpreter (conformance/run --interpreted-draw says why).
conformance_backends = get_option('b_sanitize') == 'none' ? [] : ['--backends', 'llvmpipe']
test('conformance-quick', python,
  args: [files('run'), '--quick', '--build', meson.project_build_root(),
         '--out', meson.current_build_dir() / 'report-quick'] + conformance_backends +
        (conformance_backends.length() > 0 ? ['--interpreted-draw'] : []),
  depends: [litgl_conform, litgl_oracle],
  suite: 'conformance',
  timeout: 600,
  priority: 85,
)

# The run can fail: with a threshold no float path meets, the quick sweep
# must report failures that name their seeds (and exit 1, which
# --expect-failure turns into success).
test('conformance-threshold-trips', python,
  args: [files('run'), '--quick', '--seeds', '3', '--parts', 'sweep', '--tolerance', '0.0001', '--quiet',
         '--expect-failure', '--build', meson.project_build_root(),
         '--out', meson.current_build_dir() / 'report-trips'],
  depends: [litgl_conform, litgl_oracle],
  suite: 'conformance',
  timeout: 300,
)

# litgl-conform keeps its contexts and resets them between renders (render.c):
# the answers must be those of a fresh context per render.
test('conformance-contexts', python,
  args: [files('run'), '--check-contexts', '--build', meson.project_build_root()] + conformance_backends +
        (conformance_backends.length() > 0 ? ['--interpreted-draw'] : []),
  depends: [litgl_conform],
  suite: 'conformance',
  timeout: 300,
)
