lint no_such_file.hpn
