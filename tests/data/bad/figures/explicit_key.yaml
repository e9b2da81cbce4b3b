# bad: an explicit key with a tab (crashed libfyaml 0.7.12)
figures:
  - name: a
    ? panels:	:
