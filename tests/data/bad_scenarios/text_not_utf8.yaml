# expect: :2:7: not UTF-8 text (byte 0xff)
name: ÿþ
