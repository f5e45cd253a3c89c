# Broken on purpose: nothing in the file.
