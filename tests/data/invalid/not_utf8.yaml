# a Latin-1 file
name: brücke
