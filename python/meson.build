# The Python module (python/gelview/, docs/python.md), installed for Debian's /usr/bin/python3
# (python3 on PATH when there is none) into the site directory it reads under the prefix
# (site_dir.py). It needs pandas at run time (apt-get install python3-pandas), not to install.
python_for_module = find_program('/usr/bin/python3', 'python3', required : false)
if python_for_module.found()
  python_rel_dir = run_command(python_for_module, files('site_dir.py'), get_option('prefix'),
    check : true).stdout().strip()
  python_module_dir = get_option('prefix') / python_rel_dir / 'gelview'
  # from python_module_dir up to the prefix, then to bindir
  python_up = ''
  foreach part : (python_rel_dir / 'gelview').split('/')
    python_up += '../'
  endforeach
  configure_file(input : '_install.py.in', output : '_install.py',
    configuration : {
      'GELVIEW' : get_option('prefix') / get_option('bindir') / 'gelview',
      'REL_GELVIEW' : get_option('bindir').startswith('/') ? '' : python_up + get_option('bindir') / 'gelview',
    },
    install : true, install_dir : python_module_dir)
  install_data('gelview/__init__.py', install_dir : python_module_dir)
  message('the Python module goes to ' + python_module_dir)
else
  warning('python3 not found: the gelview Python module is not installed')
endif
