target_sources(leggen_core PRIVATE replay_recording.cpp replay_source.cpp scene_frame.cpp)
