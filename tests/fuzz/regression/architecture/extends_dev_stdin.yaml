extends: /dev/stdin
name: X
