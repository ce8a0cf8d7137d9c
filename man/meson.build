# Man pages for the installed tools, written from each tool's --help
# (man/help2roff.py) so they say what the tools say.

help2roff = files('help2roff.py')
man_notes = {
  'litgl-render': ['The reference data (the teapot patches, the bunny, the Red Book materials) is not installed: the teapots and bunny scenes need --data DIR or LITGL_DATA naming a folder with teapot.bpt, bunny.ply and redbook-materials.csv; the sphere needs none.'],
  'litgl-demo': ['The reference data is not installed: the teapots and bunny scenes need --data DIR or LITGL_DATA (see litgl-render(1)).'],
  'litgl-bench': ['The reference data is not installed: the frame section needs --data DIR or LITGL_DATA (see litgl-render(1)).'],
  'litgl-run': [],
  'litgl-compare': ['Needs apitrace (apitrace, glretrace), an X server (it starts Xvfb when DISPLAY is unset) and gnuplot for the plot.'],
}
man_summary = {
  'litgl-run': 'run an unmodified OpenGL program with litgl preloaded',
  'litgl-render': 'render a lit scene headlessly through litgl',
  'litgl-demo': 'a window showing litgl\'s lighting against Mesa\'s',
  'litgl-bench': 'measure litgl\'s lighting against Mesa\'s',
  'litgl-compare': 'replay a program\'s GL calls on Mesa and on litgl and compare every frame',
}
man_command = {
  'litgl-run': [find_program('sh'), litgl_run_build],
  'litgl-render': [litgl_render],
  'litgl-demo': [litgl_demo],
  'litgl-bench': [litgl_bench],
  'litgl-compare': [python, litgl_compare_build],
}
foreach name, summary : man_summary
  note_args = []
  foreach n : man_notes[name]
    note_args += ['--note', n]
  endforeach
  custom_target(name + '.1',
    output: name + '.1',
    command: [python, help2roff, '@OUTPUT@', name, summary,
      '--version', meson.project_version(), '--hide', shared_data] + note_args
      + ['--'] + man_command[name],
    install: true,
    install_dir: get_option('mandir') / 'man1',
  )
endforeach
