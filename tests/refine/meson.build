# Adaptive shading against the per-pixel oracle (issue 11's bounds); the
# scenes that take seconds (sphere-4, sphere-8).  conformance/run and
# tests/refine/check_oracle.py by hand cover the teapots and the bunny.
foreach scene : [['sphere', '4'], ['sphere', '8']]
  test('adaptive-oracle-' + scene[0] + '-' + scene[1], python,
    args: [files('check_oracle.py'), litgl_conform, litgl_oracle, meson.current_build_dir(), scene[0], scene[1]],
    suite: 'refine', timeout: 300)
endforeach

test_refine_core = executable('test_refine_core', 'test_refine_core.c', dependencies: [refine_dep, light_dep, m_dep])
test('refine-core', test_refine_core, suite: ['unit', 'refine'], timeout: 60)
