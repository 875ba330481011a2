# Builds the C++ core twice for the browser (plain memory, and shared memory for
# cross-origin isolated pages) and once natively. Incremental: only changed sources
# are recompiled (all of them when this file's flags change).
#   make            the two WebAssembly modules, into web/public/wasm/
#   make native     a native static library with sanitizers (build/native/)

SRCS := $(shell find src -name '*.cpp' | sort)
OUT  := ../web/public/wasm
INC  := build/include

# Emscripten must not see /usr/include (it would take the host's libc headers), so
# GLM is reached through a folder that holds only a link to it.
GLM_DIR ?= /usr/include/glm
CXXFLAGS_COMMON := -std=c++17 -O3 -Wall -Wextra -Isrc -I$(INC) -fno-exceptions -fno-rtti -DGLM_FORCE_XYZW_ONLY
EMFLAGS := -msimd128 -mnontrapping-fptoint
LDFLAGS_WEB := -sMODULARIZE -sEXPORT_ES6 -sENVIRONMENT=web,worker -sALLOW_MEMORY_GROWTH \
  -sINITIAL_MEMORY=64MB -sMAXIMUM_MEMORY=2GB -sFILESYSTEM=0 \
  -sEXPORTED_RUNTIME_METHODS=['UTF8ToString','stringToUTF8','lengthBytesUTF8'] \
  -sEXPORTED_FUNCTIONS=['_malloc','_free']

# emcc is run with Debian's acorn on the module path (see README).
EMCXX := NODE_PATH=/usr/share/nodejs:$(NODE_PATH) em++

OBJ_ST := $(SRCS:src/%.cpp=build/st/%.o)
OBJ_MT := $(SRCS:src/%.cpp=build/mt/%.o)
OBJ_NV := $(SRCS:src/%.cpp=build/native/%.o)

all: $(OUT)/easel.mjs $(OUT)/easel-mt.mjs
st: $(OUT)/easel.mjs

$(INC)/glm:
	@mkdir -p $(INC)
	ln -sfn $(GLM_DIR) $(INC)/glm

build/st/%.o: src/%.cpp Makefile | $(INC)/glm
	@mkdir -p $(dir $@)
	$(EMCXX) $(CXXFLAGS_COMMON) $(EMFLAGS) -MMD -MP -c $< -o $@

build/mt/%.o: src/%.cpp Makefile | $(INC)/glm
	@mkdir -p $(dir $@)
	$(EMCXX) $(CXXFLAGS_COMMON) $(EMFLAGS) -pthread -MMD -MP -c $< -o $@

# -g1: line tables only, all a sanitizer report needs to name a file and line; full
# -g doubles the build for nothing the check uses.
build/native/%.o: src/%.cpp Makefile | $(INC)/glm
	@mkdir -p $(dir $@)
	$(CXX) $(CXXFLAGS_COMMON) -O1 -g1 -pthread -fsanitize=address,undefined -MMD -MP -c $< -o $@

$(OUT)/easel.mjs: $(OBJ_ST)
	@mkdir -p $(OUT)
	$(EMCXX) $(CXXFLAGS_COMMON) $(EMFLAGS) $(LDFLAGS_WEB) $^ -o $@

# Shared memory lets the page read finished frames in place, and the raster stage
# draw on every core (see docs/design.md, Threads). The pool of workers starts with
# the module, one for each core but the render thread's, so that a frame never waits
# for a worker to load; available_threads() (core/threads.cpp) counts the same cores.
# At least one: with none, 3.1.6's start waits for a worker that never comes.
POOL := Math.max(1,Math.min(navigator.hardwareConcurrency,8)-1)
$(OUT)/easel-mt.mjs: $(OBJ_MT)
	@mkdir -p $(OUT)
	$(EMCXX) $(CXXFLAGS_COMMON) $(EMFLAGS) -pthread -sPTHREAD_POOL_SIZE='$(POOL)' $(LDFLAGS_WEB) $^ -o $@

native: build/native/libeasel.a
build/native/libeasel.a: $(OBJ_NV)
	ar rcs $@ $^

# make check: the native stress check of the pipeline through the C API
# (tools/check.cpp), linked with the sanitized library; any sanitizer report fails it.
check: build/native/check
build/native/check: tools/check.cpp build/native/libeasel.a Makefile
	$(CXX) $(CXXFLAGS_COMMON) -O1 -g1 -pthread -fsanitize=address,undefined -fno-sanitize-recover=all $< build/native/libeasel.a -o $@
.PHONY: check

# make fuzz: the libFuzzer targets, one per fuzz/*.cpp, into build/fuzz/ (run them
# with scripts/fuzz.mjs). The core is built a fourth time, by clang with coverage
# and AddressSanitizer and UndefinedBehaviorSanitizer; each target links it with
# libFuzzer and zlib, the reference the gzip target compares against.
FUZZ_CXX ?= clang++
FUZZ_SRCS := $(sort $(wildcard fuzz/*.cpp))
FUZZ_BINS := $(FUZZ_SRCS:fuzz/%.cpp=build/fuzz/%)
FUZZ_FLAGS := $(CXXFLAGS_COMMON) -O1 -g1
OBJ_FZ := $(SRCS:src/%.cpp=build/fuzz/obj/%.o)

build/fuzz/obj/%.o: src/%.cpp Makefile | $(INC)/glm
	@mkdir -p $(dir $@)
	$(FUZZ_CXX) $(FUZZ_FLAGS) -fsanitize=fuzzer-no-link,address,undefined -MMD -MP -c $< -o $@

build/fuzz/libeasel.a: $(OBJ_FZ)
	ar rcs $@ $^

build/fuzz/%: fuzz/%.cpp build/fuzz/libeasel.a Makefile
	$(FUZZ_CXX) $(FUZZ_FLAGS) -fsanitize=fuzzer,address,undefined -MMD -MP -MF $@.d $< build/fuzz/libeasel.a -lz -o $@

fuzz: $(FUZZ_BINS)
.PHONY: fuzz
-include $(OBJ_FZ:.o=.d) $(FUZZ_BINS:=.d)

clean:
	rm -rf build $(OUT)

.PHONY: all st native clean
-include $(OBJ_ST:.o=.d) $(OBJ_MT:.o=.d) $(OBJ_NV:.o=.d)
