# Thin wrapper over ./run.sh (the single entry point; see README.md).
.PHONY: demo test test-core test-freecad test-gui fc10 gui bench install
demo test test-core test-freecad test-gui fc10 gui bench install:
	./run.sh $@
