# expect: :2:9: control character 0x07
name: ab
