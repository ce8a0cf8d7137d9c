# Adaptive shading against the per-pixel oracle (issue 11's bounds), the
# four scenes of the done-when (the teapots and the bunny take ~20 s each).
foreach scene : [['sphere', '4'], ['sphere', '8'], ['teapots', '0'], ['bunny', '0']]
  test('adaptive-oracle-' + scene[0] + '-' + scene[1], python,
    args: [files('check_oracle.py'), litgl_conform, litgl_oracle, meson.current_build_dir(), scene[0], scene[1]],
    suite: 'refine', timeout: 300)
endforeach

# The wobble's orbit frames 13 and 43 of sphere-8 (litgl-bench --trade): a
# silhouette pixel the original triangles leave out, which the pieces took
# in before src/refine/outline.c (max 16 levels off the oracle).
foreach frame : ['13', '43']
  test('adaptive-oracle-orbit-' + frame, python,
    args: [files('check_oracle.py'), litgl_conform, litgl_oracle, meson.current_build_dir(), 'sphere', '8', frame, '60'],
    suite: 'refine', timeout: 120)
endforeach

test_refine_core = executable('test_refine_core', 'test_refine_core.c', dependencies: [refine_dep, light_dep, m_dep])
test('refine-core', test_refine_core, suite: ['unit', 'refine'], timeout: 60)
