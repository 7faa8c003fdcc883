# Official SSL wire formats (written for this project from the published field
# numbers) plus the sslkit stream envelope, as one library: sslkit_proto.
file(GLOB SSLKIT_PROTOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.proto)
set(SSLKIT_PROTO_OUT ${CMAKE_BINARY_DIR}/generated/proto)
file(MAKE_DIRECTORY ${SSLKIT_PROTO_OUT})
set(SSLKIT_PROTO_SRCS)
set(SSLKIT_PROTO_HDRS)
foreach(proto ${SSLKIT_PROTOS})
  get_filename_component(stem ${proto} NAME_WE)
  list(APPEND SSLKIT_PROTO_SRCS ${SSLKIT_PROTO_OUT}/${stem}.pb.cc)
  list(APPEND SSLKIT_PROTO_HDRS ${SSLKIT_PROTO_OUT}/${stem}.pb.h)
endforeach()
add_custom_command(
  OUTPUT ${SSLKIT_PROTO_SRCS} ${SSLKIT_PROTO_HDRS}
  COMMAND protobuf::protoc --cpp_out=${SSLKIT_PROTO_OUT} -I${CMAKE_CURRENT_SOURCE_DIR} ${SSLKIT_PROTOS}
  DEPENDS ${SSLKIT_PROTOS} protobuf::protoc
  COMMENT "protoc: SSL wire formats and the sslkit envelope"
  VERBATIM)
add_library(sslkit_proto STATIC ${SSLKIT_PROTO_SRCS})
target_include_directories(sslkit_proto SYSTEM PUBLIC ${SSLKIT_PROTO_OUT})
target_link_libraries(sslkit_proto PUBLIC protobuf::libprotobuf)
