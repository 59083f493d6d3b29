# an empty file has no required key
