costs:
map: {}
render: ~
