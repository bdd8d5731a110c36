# showme_dds: the thin C++ layer over Cyclone DDS's C API (RAII entities, typed readers/writers,
# QoS profiles, request/reply). It knows the domain types but nothing of how they are computed.
showme_add_library(showme_dds
  SOURCES
    src/conversions.cpp
    src/discovery.cpp
    src/entity.cpp
    src/error.cpp
    src/participant.cpp
    src/qos.cpp
    src/rpc_support.cpp
    src/service_runtime.cpp
    src/topic.cpp
    src/waitset.cpp
  PUBLIC_DEPENDS showme::showme_core showme::showme_idl CycloneDDS::ddsc spdlog::spdlog fmt::fmt Threads::Threads)
