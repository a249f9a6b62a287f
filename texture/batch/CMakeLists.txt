# The batched interface over any filter: BatchLookup keeps a filter's plan (texture/filters/batch_plan.h).
tt_library(tt_texture_batch SOURCES batch_lookup.cpp PUBLIC tt_texture_filters)
