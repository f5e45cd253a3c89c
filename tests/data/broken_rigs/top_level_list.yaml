# Broken on purpose: the file is a list, not a mapping.
- name: broken rig
- shaft: []
