leanguard_executable(plant_node OUTPUT_NAME plant SOURCES plant_main.cpp DEPS leanguard_dds)
