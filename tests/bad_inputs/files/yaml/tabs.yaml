robot: irb120
problem:
	N: 20
