# End-to-end latency: LeanGuard's four processes against the same hops in bare Fast DDS.
leanguard_executable(bare_chain SOURCES bare_chain_main.cpp DEPS leanguard_idl fastrtps)
