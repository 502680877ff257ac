// Test include: the pattern the dispatch test expects, shared by its two writers.
uint patternValue(uvec2 p, uint seed) { return p.x * 1000u + p.y * 7u + seed * SCALE; }
