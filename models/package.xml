<package format="2"><name>c4drake</name><version>0.1.0</version><description>c4drake models</description><maintainer email="dev@c4drake.invalid">c4drake</maintainer><license>BSD</license></package>
