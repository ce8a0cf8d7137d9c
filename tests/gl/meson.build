# GL-level tests: litgl linked directly, OSMesa underneath.  litgl comes
# first on the link line so its entry points are the ones the test calls.
gl_harness = static_library('gl_harness', 'harness.c',
  dependencies: [litgl_dep, light_dep, lit_state_dep, osmesa_dep, m_dep])

gl_test_deps = [litgl_dep, light_dep, lit_state_dep.partial_dependency(includes: true), osmesa_dep, m_dep]

# The feedback tests whose time went to Mesa's LLVM draw path (setters,
# parity, sources, sources-overlap, blindspots, departures) take Mesa's
# GL_FEEDBACK colours from the draw module's interpreter (DRAW_USE_LLVM=0,
# one of the brief's Mesa references): the LLVM path compiles a vertex
# shader in every new context, some 90% of their CPU time (setters 30.3 ->
# 1.1 CPU-s, parity 14.7 -> 1.5), and every case's figures are the same
# either way.  Their GL 1.x calls need nothing of the GL 4.5 context the
# LLVM path gives (without it Mesa offers GL 3.0); the other tests here,
# which draw with primitive restart, base vertex and newer commands, keep it.
gl_interpreted_feedback = ['DRAW_USE_LLVM=0']
gl_feedback_tests = ['setters', 'parity', 'sources', 'blindspots', 'departures']

foreach t : ['parity', 'state', 'departures', 'dlist', 'attrib', 'pixels', 'sources', 'immediate', 'raster', 'eval', 'client_attrib', 'twoside', 'buffer_writes', 'dlist_pbo', 'leniency', 'dlist_commands', 'dlist_draws', 'setters', 'dlist_blocks', 'lit_draws', 'dlist_nested_begin', 'material_backend', 'lent_immediate']
  exe = executable('test_' + t, 'test_' + t + '.c',
    link_with: gl_harness,
    dependencies: gl_test_deps)
  test(t, exe, suite: 'gl', timeout: 300, priority: {'setters': 60, 'parity': 50}.get(t, 0),
    env: gl_feedback_tests.contains(t) ? gl_interpreted_feedback : [])
  if t == 'sources'
    test_sources_exe = exe
  endif
endforeach

# Every vertex-source scenario again with every lit draw of independent
# primitives from 64 vertices on drawn in pieces, lit on a second thread
# (src/vertex/overlap.c).
test('sources-overlap', test_sources_exe, suite: 'gl', timeout: 300, env: ['LITGL_OVERLAP=64'] + gl_interpreted_feedback)

# The environment variables, each in a process of its own.
test_env = executable('test_env', 'test_env.c', link_with: gl_harness, dependencies: gl_test_deps)
test('env-default', test_env, args: ['float', 'lit'], suite: 'gl',
  env: ['LITGL_PRECISION=', 'LITGL_BYPASS='])
test('env-precision-double', test_env, args: ['double', 'lit'], suite: 'gl', env: ['LITGL_PRECISION=double'])
test('env-precision-fast', test_env, args: ['fast', 'lit'], suite: 'gl', env: ['LITGL_PRECISION=fast'])
test('env-bypass', test_env, args: ['float', 'bypass'], suite: 'gl', env: ['LITGL_BYPASS=1'])

# Hostile input (issue 13): sparse index ranges, lists, conversions, evaluators.
foreach t : ['sparse', 'hostile', 'imm_pieces', 'blindspots', 'frustum', 'array_types', 'buffer_leak', 'negative_stride', 'byte_arrays']
  test(t, executable('test_' + t, 'test_' + t + '.c', link_with: gl_harness, dependencies: gl_test_deps),
    suite: 'gl', timeout: 300, env: gl_feedback_tests.contains(t) ? gl_interpreted_feedback : [])
endforeach
# Adaptive shading (src/refine): crack-freeness from every source and
# primitive, attributes, budget, step-aside cases, GL_EQUAL multipass.
test_adaptive = executable('test_adaptive', 'test_adaptive.c', link_with: gl_harness, dependencies: gl_test_deps)
test('adaptive', test_adaptive, suite: ['gl', 'refine'], timeout: 300)
# State commands GL refuses inside glBegin, in a lit glBegin litgl buffers.
test('begin_state', executable('test_begin_state', 'test_begin_state.c', link_with: gl_harness,
  dependencies: gl_test_deps), suite: 'gl', timeout: 120)
# Triangles covering no pixel centre still reach a multisampled framebuffer.
test('adaptive-msaa', executable('test_adaptive_msaa', 'test_adaptive_msaa.c', link_with: gl_harness,
  dependencies: gl_test_deps), suite: ['gl', 'refine'], timeout: 120)
# LITGL_SPECULAR (Phong's specular, a litgl extension) through GL.
test_phong_gl = executable('test_phong', 'test_phong.c', link_with: gl_harness, dependencies: gl_test_deps)
test('phong-default', test_phong_gl, args: ['blinn'], suite: 'gl', env: ['LITGL_SPECULAR=', 'LITGL_BYPASS='])
test('phong-env', test_phong_gl, args: ['phong'], suite: 'gl', env: ['LITGL_SPECULAR=phong', 'LITGL_BYPASS='])
# litgl's colour array lent to the backend between lit draws (issue 12,
# src/backend/emit.c): every way the program sees array state sees its own.
test('lent_arrays', executable('test_lent_arrays', 'test_lent_arrays.c', link_with: gl_harness,
  dependencies: gl_test_deps), suite: 'gl', timeout: 300)
# The backend's current values after lit blocks, not given again while it has them (issue 12).
test('current_after_blocks', executable('test_current_after_blocks', 'test_current_after_blocks.c', link_with: gl_harness, dependencies: gl_test_deps), suite: 'gl')

# Every exported command inside a display list being compiled, on OSMesa
# alone, under litgl and under LITGL_BYPASS: the same errors at once, at
# glEndList and at glCallList in every case (compile_probe.c).
compile_probe_calls = custom_target('compile_probe_calls',
  input: [files('gen_compile_probe.py'), gl_registry, api_exports_txt],
  output: 'compile_probe_calls.c',
  command: [python, '@INPUT0@', '--registry', '@INPUT1@', '--exports', '@INPUT2@', '--out', '@OUTPUT@'])
compile_probe_litgl = executable('compile-probe-litgl', 'compile_probe.c', compile_probe_calls,
  dependencies: [litgl_dep, osmesa_dep])
compile_probe_mesa = executable('compile-probe-mesa', 'compile_probe.c', compile_probe_calls,
  dependencies: [osmesa_dep])
# The whole table (11100 cases, 3 runs: minutes; suite audit), and in the
# gl suite the commands of issue 15's gaps: the direct-state-access and
# compressed texture images, aliases of GL 1.x commands, packed
# attributes, array draws, glActiveTexture.
compile_probe_args = [files('compare_compile_probe.py'), '--mesa', compile_probe_mesa,
  '--litgl', compile_probe_litgl, '--known', files('compile_probe_known.txt')]
test('compile-probe', python,
  args: compile_probe_args + ['--save', meson.current_build_dir() / 'compile-probe'],
  suite: 'audit', timeout: 3600, priority: 90)
test('compile-probe-gaps', python,
  args: compile_probe_args + ['--only', 'glTextureImage,glTextureSubImage,glMultiTex,glCompressed,glCopyTex,' +
    'glCopyMultiTex,glBindTextureEXT,glBlend,glColorP,glVertexAttribP,glDraw,glMultiDraw,glActiveTexture,' +
    'glWindowPos,glPointParameter,glNamedProgramString,glColorPointer,glVertexPointer,glBegin',
    '--kinds', 'list,begin'],
  # A subset of compile-probe: tools/dev test's first pass, which runs the
  # audit suite, leaves it out (--no-suite audit-subset); the sanitizer
  # pass, without the audit, runs it.
  suite: ['gl', 'audit-subset'], timeout: 900, priority: 80)
# Every hand-written command between the program's own glBegin and glEnd
# (no list), on OSMesa alone, under litgl and under LITGL_BYPASS, where
# litgl must be transparent: the same errors (issue 15).
test('begin-probe', python,
  args: compile_probe_args + ['--only-from', files('../../src/api/handled.txt'), '--kinds', 'imm0'],
  suite: 'gl', timeout: 300, priority: 40)
# A list's glEnable called between the program's glBegin and glEnd:
# refused by Mesa 22.3.6 as by litgl (issue 15; LITGL_BYPASS answered
# glIsEnabled from litgl's state, which the bypassed GL_COMPILE had moved).
test('dlist_nested_begin-enable', executable('test_dlist_nested_begin_enable', 'test_dlist_nested_begin.c',
  link_with: gl_harness, dependencies: gl_test_deps), args: ['glEnable in the list'], suite: 'gl',
  timeout: 300)
# LITGL_BYPASS with the backend's own lists: GL_COMPILE changes nothing,
# the queries answer the backend's state (issue 15).
test('bypass_lists', executable('test_bypass_lists', 'test_bypass_lists.c', link_with: gl_harness,
  dependencies: gl_test_deps), suite: 'gl', timeout: 300)
# Compiled commands Mesa's lists hold in another form (src/dlist/list_forms.c).
test('list_forms', executable('test_list_forms', 'test_list_forms.c', link_with: gl_harness,
  dependencies: gl_test_deps), suite: 'gl', timeout: 300)
# Vertex array objects and generic attribute 0 as the position (src/api/vao.c).
test('vao', executable('test_vao', 'test_vao.c', link_with: gl_harness,
  dependencies: gl_test_deps), suite: 'gl', timeout: 300)
# Commands run at once inside the glBegin of a list compiled with
# GL_COMPILE_AND_EXECUTE: answered as Mesa's executor, outside glBegin
# there, answers them (issue 15); on OSMesa alone the same answers.
test('cae_begin', executable('test_cae_begin', 'test_cae_begin.c', dependencies: [litgl_dep, osmesa_dep]),
  suite: 'gl', timeout: 60)
test('cae_begin-mesa', executable('test_cae_begin_mesa', 'test_cae_begin.c', dependencies: [osmesa_dep]),
  suite: 'gl', timeout: 60)
