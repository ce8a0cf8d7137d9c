# The tools end to end.
if is_variable('litgl_render')
  check_render = files('check_render.py')
  test('render-teapots', python, args: [check_render, litgl_render], suite: 'tools', timeout: 300)
  test('render-teapots-immediate', python, args: [check_render, litgl_render, '--immediate'],
    suite: 'tools', timeout: 300)
  test('render-teapots-double', python, args: [check_render, litgl_render, '--precision', 'double'],
    suite: 'tools', timeout: 300)
  test('render-specular', python, args: [files('check_specular.py'), litgl_render], suite: 'tools', timeout: 300)
endif
# The image module, loaded on first use (tools/common/image.c).
if is_variable('litgl_render')
  test('image-module', python,
    args: [files('check_image_module.py'), litgl_render, litgl_image_module, litgl_conform],
    suite: 'tools', timeout: 120)
endif
