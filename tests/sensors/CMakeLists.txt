# plugin/src/sensors: the IMU, the noise, the sensor set.
castor_add_test(castor_sensors_tests
  SOURCES
    test_imu.cpp
    test_sensor_set.cpp
  LIBS castor::core)
