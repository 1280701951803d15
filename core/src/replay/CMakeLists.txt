target_sources(leggen_core PRIVATE gait_export.cpp replay_recording.cpp replay_source.cpp scene_frame.cpp)
