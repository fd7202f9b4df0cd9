test no_such_folder
# covers E0806
