// All of swima::dds in one include.
#pragma once

#include "dds/c_fields.h"
#include "dds/cdr_sample.h"
#include "dds/discovery.h"
#include "dds/entity.h"
#include "dds/error.h"
#include "dds/participant.h"
#include "dds/project_config.h"
#include "dds/qos.h"
#include "dds/raw_reader.h"
#include "dds/raw_writer.h"
#include "dds/reader.h"
#include "dds/sample.h"
#include "dds/topic.h"
#include "dds/topic_traits.h"
#include "dds/waitset.h"
#include "dds/writer.h"
