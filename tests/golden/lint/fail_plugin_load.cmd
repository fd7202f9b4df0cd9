solve unimplemented/roads.hpn unimplemented/trip.hpn --plugin ./no_such_plugin.so --plugin ../../../README.md
# covers E0810
