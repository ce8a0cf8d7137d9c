# litgl-demo (tools/demo): its keys without a window (demo-controls, also
# in the unit suite so tools/dev runs it under the sanitizers), and
# the window itself on an Xvfb that check_demo.py starts and stops for
# each scenario.  litgl_demo is not guarded with is_variable: a build
# without the demo fails here instead of quietly running no demo test.

# The controls call tc_scene_default_tess, which lives in scene.c beside
# its gl* calls, so the link needs a GL: litgl's, never called here.
demo_test_controls = executable('test_controls', 'test_controls.c',
  dependencies: [demo_controls_dep, litgl_dep])
test('demo-controls', demo_test_controls, suite: ['demo', 'unit'], timeout: 60)

demo_image_stats = executable('demo-image-stats', 'image_stats.c',
  dependencies: tools_common_dep)
check_demo = files('check_demo.py')
foreach scenario : ['help', 'linkage', 'default-teapots', 'default-sphere', 'default-bunny',
                    'modes', 'script', 'keys-sphere', 'keys-teapots', 'live', 'parity']
  test('demo-' + scenario, python,
    args: [check_demo, scenario, litgl_demo, litgl_render, demo_image_stats],
    suite: 'demo', timeout: 600, priority: scenario == 'parity' ? 55 : 0)
endforeach
