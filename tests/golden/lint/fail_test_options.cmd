test inputs/bad_test_options
# covers E0809
