name: broken
codelets:
	c: {type: test.source}
