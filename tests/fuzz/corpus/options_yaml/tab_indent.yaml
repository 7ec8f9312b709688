map:
	level_on_road: false
