learn inputs/learn/unknown_object.jsonl
# covers E0814
