// Gpu: the whole public GPU layer in one include.
#pragma once

#include "gpu/Buffer.h"
#include "gpu/CommandList.h"
#include "gpu/ComputePipeline.h"
#include "gpu/Device.h"
#include "gpu/Formats.h"
#include "gpu/GpuReadback.h"
#include "gpu/GpuTimer.h"
#include "gpu/ImageReadback.h"
#include "gpu/PipelineBatch.h"
#include "gpu/PipelineCache.h"
#include "gpu/Reflection.h"
#include "gpu/ShaderCompiler.h"
#include "gpu/ShaderVars.h"
#include "gpu/Texture.h"
