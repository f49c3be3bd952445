# sotool tests come with sotool
