solve unimplemented/roads.hpn unimplemented/trip.hpn
# covers E0416
